#include "workflow/report_figures.hpp"

#include <algorithm>
#include <fstream>
#include <regex>

#include "common/atomic_file.hpp"
#include "common/plot_runner.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// RUN/frames/t{t_sim_s}s_{t_exp_h}h_photo.png (render/frame_files.hpp), sorted by time.
json frame_list(const fs::path& run_dir) {
  static const std::regex name(R"(t([0-9.]+)s_([0-9.]+)h_photo\.png)");
  json frames = json::array();
  std::vector<std::pair<double, json>> found;
  if (!fs::is_directory(run_dir / "frames")) return frames;
  for (const auto& e : fs::directory_iterator(run_dir / "frames")) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (std::regex_match(f, m, name))
      found.push_back({std::stod(m[1]), {{"png", fs::absolute(e.path()).string()},
                                         {"t_sim_s", std::stod(m[1])}, {"t_exp_h", std::stod(m[2])}}});
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [t, j] : found) frames.push_back(j);
  return frames;
}

json strip_data(const FigureRun& r, const std::string& title) {
  const Snapshot& s = r.final_snapshot;
  json j = {{"title", title}, {"frames", frame_list(r.dir)}, {"box_width_mm", s.box_width_mm},
            {"box_height_mm", s.box_height_mm}, {"surface_y_mm", s.surface_y_mm}};
  if (s.interface_y_mm) j["interface_y_mm"] = *s.interface_y_mm;
  return j;
}

void write_json(const fs::path& p, const json& j) { write_file_atomic(p, j.dump(1) + "\n"); }

}  // namespace

json write_report_figures(const std::vector<FigureRun>& runs, const fs::path& out) {
  json figures = json::array();
  const fs::path data = out / "data", fig = out / "figures";
  auto first_of = [&](const std::string& c) {
    const auto it = std::find_if(runs.begin(), runs.end(), [&](const FigureRun& r) { return r.case_name == c; });
    return it == runs.end() ? nullptr : &*it;
  };
  if (const FigureRun* u = first_of("uniform"); u && !frame_list(u->dir).empty()) {
    write_json(data / "fig9_uniform_strip.json", strip_data(*u, "uniform soil, seed " + std::to_string(u->seed)));
    run_plot_script("report_strip.py", {(data / "fig9_uniform_strip.json").string(), (fig / "fig9_uniform_strip.png").string()});
    figures.push_back({{"file", "figures/fig9_uniform_strip.png"},
                       {"caption", "Fig. 9 analogue: the root in uniform soil at the output times, labelled with the "
                                   "simulated time and the experiment's time (905 h per simulated second, Table 2)."}});
  }
  if (const FigureRun* t = first_of("two_layer"); t && !frame_list(t->dir).empty()) {
    write_json(data / "fig11_two_layer_strip.json", strip_data(*t, "two-layer soil, seed " + std::to_string(t->seed)));
    run_plot_script("report_strip.py",
                    {(data / "fig11_two_layer_strip.json").string(), (fig / "fig11_two_layer_strip.png").string()});
    figures.push_back({{"file", "figures/fig11_two_layer_strip.png"},
                       {"caption", "Fig. 11 analogue: the root in the two-layer soil (soft 2.0 g/cm³ over hard "
                                   "4.0 g/cm³); the dashed line is the layer interface of the settled bed."}});
  }
  json series = json::array();
  json loglog = json::array();
  for (const FigureRun& r : runs) {
    json s = {{"case", r.case_name}, {"seed", r.seed}};
    for (const char* k : {"t_sim_s", "t_exp_h", "root_length_mm", "tip_depth_mm", "cap_reaction_N"}) s[k] = json::array();
    for (const auto& row : r.timeseries) {
      s["t_sim_s"].push_back(row.t_sim_s);
      s["t_exp_h"].push_back(row.t_exp_h);
      s["root_length_mm"].push_back(row.root_length_mm);
      s["tip_depth_mm"].push_back(row.tip_depth_mm);
      s["cap_reaction_N"].push_back(row.cap_reaction_N);
    }
    series.push_back(s);
    loglog.push_back({{"case", r.case_name}, {"seed", r.seed}, {"measurement", fs::absolute(r.measurement_json).string()}});
  }
  if (!series.empty()) {
    write_json(data / "timeseries.json", series);
    run_plot_script("report_timeseries.py", {(data / "timeseries.json").string(), (fig / "growth.png").string(),
                                             (fig / "fig10_cap_reaction.png").string()});
    figures.push_back({{"file", "figures/growth.png"},
                       {"caption", "Root length and tip depth below the surface against the experiment's time: every "
                                   "seed (thin), the ensemble mean and its min–max band."}});
    figures.push_back({{"file", "figures/fig10_cap_reaction.png"},
                       {"caption", "Fig. 10 analogue: root-cap reaction against tip depth, each seed's running mean "
                                   "(thin), the ensemble mean and its min–max band."}});
    write_json(data / "loglog.json", loglog);
    run_plot_script("report_loglog.py", {(data / "loglog.json").string(), (fig / "loglog.png").string()});
    figures.push_back({{"file", "figures/loglog.png"},
                       {"caption", "Box counts of every final root's exact mask (thinned), log–log, with the fitted "
                                   "range and D ± 95 % CI per seed."}});
  }
  return figures;
}

json write_penetrometer_figure(const json& study, const std::vector<FigureRun>& roots, const fs::path& out) {
  json data = study;
  data["roots"] = json::array();
  for (const FigureRun& r : roots) {
    if (r.case_name != "uniform") continue;
    json s = {{"seed", r.seed}, {"tip_depth_mm", json::array()}, {"cap_reaction_N", json::array()}};
    for (const auto& row : r.timeseries) {
      if (row.t_sim_s <= 0) continue;
      s["tip_depth_mm"].push_back(row.tip_depth_mm);
      s["cap_reaction_N"].push_back(row.cap_reaction_N);
    }
    data["roots"].push_back(s);
  }
  write_json(out / "data" / "penetrometer.json", data);
  run_plot_script("report_penetrometer.py",
                  {(out / "data" / "penetrometer.json").string(), (out / "figures" / "penetrometer.png").string()});
  return json::array({{{"file", "figures/penetrometer.png"},
                       {"caption", "Penetrometer in the uniform scene's beds, beside Fig. 10: tip resistance against "
                                   "depth for each probe (ensemble mean, 95 % band across beds), the roots' cap "
                                   "reaction on the same axes, the growth spring's largest push and the depth where "
                                   "the root-like probe reaches it; pressure F / (D × 10 mm); tip against shaft force."}}});
}

json gather_studies(const fs::path& dir, const fs::path& out) {
  json j = {{"dir", fs::absolute(dir).string()}, {"figures", json::array()}};
  fs::create_directories(out / "studies");
  std::vector<fs::path> pngs;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".png") pngs.push_back(e.path());
  std::sort(pngs.begin(), pngs.end());
  for (const auto& p : pngs) {
    const std::string name = fs::relative(p, dir).string();
    std::string flat = name;
    std::replace(flat.begin(), flat.end(), '/', '_');
    fs::copy_file(p, out / "studies" / flat, fs::copy_options::overwrite_existing);
    j["figures"].push_back({{"file", "studies/" + flat}, {"caption", name}});
  }
  for (const char* f : {"stability.json", "speed_accuracy.json"}) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (e.path().filename() != f) continue;
      std::ifstream in(e.path());
      json s;
      try {
        in >> s;
      } catch (const std::exception&) {
        continue;
      }
      // Headline numbers: every top-level number, string or boolean (arrays and tables stay in the file).
      json head;
      for (auto it = s.begin(); it != s.end(); ++it)
        if (it->is_primitive()) head[it.key()] = *it;
      j[fs::path(f).stem().string()] = {{"file", fs::absolute(e.path()).string()}, {"headline", head}};
      break;
    }
  }
  return j;
}

}  // namespace rootdem::workflow
