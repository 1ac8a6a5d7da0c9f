#include "workflow/study_speed_accuracy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include "common/json.hpp"
#include <sstream>

#include <gsl/gsl_cdf.h>

#include "analysis/analyze.hpp"
#include "workflow/ensemble_stats.hpp"
#include "workflow/pareto.hpp"
#include "workflow/root_measure.hpp"
#include "workflow/run_files.hpp"
#include "workflow/run_summary.hpp"
#include "workflow/sample_stats.hpp"
#include "workflow/scene_stability.hpp"
#include "workflow/sweep_plan.hpp"
#include "workflow/sweep_runner.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/plot_runner.hpp"
#include "common/program_paths.hpp"
#include "render/frame_renderer.hpp"
#include "sim/scene_toml.hpp"
#include "sim/snapshot_io.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
using Overrides = SceneOverrides;

// The paper's uniform scene at reduced size: the same laws, constants and sizes in a 40 mm box, a
// short growth. Written into every sweep file, so the runs say what they are.
struct Scale {
  int seeds;
  Overrides base;
};

Scale scale_of(bool quick) {
  // Quick: 600 disks in a 20 mm box (a bed about 50 mm deep), 0.06 s of growth (about 24 mm of
  // root). Full: the test scene's 1,200 disks in a 40 mm box, 0.07 s of growth.
  if (quick)
    return {6,
            {{"soil.count", "600"}, {"box.width_mm", "20.0"}, {"box.height_mm", "70.0"},
             {"box.generation_height_mm", "125.0"}, {"consolidation.duration_s", "0.22"}, {"root.n0_x_mm", "10.0"},
             {"root.n0_y_mm", "42.0"}, {"growth.duration_s", "0.06"},
             {"output.times_s", "[0.0, 0.06]"}, {"output.checkpoint_every_s", "0.03"}}};
  return {20,
          {{"soil.count", "1200"}, {"box.width_mm", "40.0"}, {"box.height_mm", "60.0"},
           {"box.generation_height_mm", "120.0"}, {"consolidation.duration_s", "0.3"}, {"root.n0_x_mm", "20.0"},
           {"root.n0_y_mm", "40.0"}, {"growth.duration_s", "0.07"},
           {"output.times_s", "[0.0, 0.07]"}, {"output.checkpoint_every_s", "0.035"}}};
}

struct SimConfig {
  std::string name, knob, value;
  Overrides set;
  bool is_default = false, is_reference = false;
};

// `shipped` is the base scene: its bed step (consolidation) and growth step (the root's limit).
std::vector<SimConfig> sim_configs(bool quick, const Scale& sc, const SceneDef& shipped) {
  std::vector<SimConfig> c;
  const double bed_dt = shipped.numerics.dt_s, growth_dt = shipped.numerics.growth_step_s();
  // Reference: both steps halved, nothing asleep — the most faithful configuration tried.
  c.push_back({"reference",
               "reference",
               "dt " + toml_float(bed_dt / 2) + " s (growth " + toml_float(growth_dt / 2) + " s), sleeping off",
               {{"numerics.dt_s", toml_float(bed_dt / 2)},
                {"numerics.growth_dt_s", toml_float(growth_dt / 2)},
                {"sleeping.enabled", "false"}},
               false,
               true});
  c.push_back({"default", "default", "shipped defaults", {}, true});
  // The dt knob scales the bed's step (1.25 × the shipped 2.0e-5 s is LAMMPS's 2.5e-5 s, past the
  // caged-disk onset: experiments/stability). The growth step scales with it when finer and stays
  // at the root's limit when coarser (a coarser one is past the chain's critical step).
  for (double f : quick ? std::vector<double>{0.75, 1.25} : std::vector<double>{0.75, 1.25, 1.5}) {
    const double dt = f * bed_dt, growth = std::min(growth_dt, f * growth_dt);
    c.push_back({"dt_" + toml_float(dt),
                 "dt",
                 toml_float(dt) + " s (growth " + toml_float(growth) + " s)",
                 {{"numerics.dt_s", toml_float(dt)}, {"numerics.growth_dt_s", toml_float(growth)}}});
  }
  c.push_back({"damping_lighter_mass", "damping", "lighter_mass", {{"contacts.damping", "\"lighter_mass\""}}});
  if (!quick)
    c.push_back({"damping_table", "damping", "table (dt 8e-6 s)",
                 {{"contacts.damping", "\"table\""}, {"numerics.dt_s", "8.0e-6"}, {"numerics.growth_dt_s", "0.0"}}});
  c.push_back({"sleep_off", "sleeping", "off", {{"sleeping.enabled", "false"}}});
  c.push_back({"sleep_velocity_5", "sleeping", "velocity 5 mm/s", {{"sleeping.velocity_mm_s", "5.0"}}});
  if (!quick) c.push_back({"sleep_velocity_1", "sleeping", "velocity 1 mm/s", {{"sleeping.velocity_mm_s", "1.0"}}});
  c.push_back({"wake_radius_5", "sleeping", "wake radius 5 mm", {{"sleeping.wake_radius_mm", "5.0"}}});
  if (!quick) c.push_back({"wake_radius_20", "sleeping", "wake radius 20 mm", {{"sleeping.wake_radius_mm", "20.0"}}});
  // Coarser soil: every radius × 1.5, 1/2.25 as many disks (same solid area).
  std::string count = "600";
  for (const auto& [k, v] : sc.base)
    if (k == "soil.count") count = v;
  c.push_back({"coarse_soil", "particle count", "radii × 1.5",
               {{"soil.radii_mm", "[1.5, 0.75, 0.45]"}, {"soil.count", std::to_string(std::lround(std::stod(count) / 2.25))}}});
  // The shipped default is every core (threads = 0); one thread is the alternative.
  c.push_back({"threads_1", "threads", "1 thread", {{"numerics.threads", "1"}}});
  return c;
}

// A configuration whose damping rule makes the shipped step unstable runs at 95 % of its critical
// step instead (the study compares stable configurations).
void keep_stable(SimConfig& c, const fs::path& scene, const Overrides& base) {
  std::vector<SceneOverride> all;
  for (const auto& [k, v] : base) all.push_back({k, v});
  for (const auto& [k, v] : c.set) all.push_back({k, v});
  const SceneDef s = load_scene(scene, all);
  const StabilityReport r = scene_stability(s);
  if (s.numerics.dt_s > r.bed_critical_dt_s || s.numerics.growth_step_s() > r.critical_dt_s) {
    const std::string dt = toml_float(0.95 * r.critical_dt_s);
    c.set.push_back({"numerics.dt_s", dt});
    c.set.push_back({"numerics.growth_dt_s", "0.0"});
    c.value += " (dt " + dt + " s)";
  }
}

struct RunResult {
  double tip_depth_mm = NAN, root_length_mm = NAN, fractal_dimension = NAN, cap_reaction_N = NAN;
  double growth_wall_s = NAN, consolidation_wall_s = NAN;
  double work_element_steps = NAN;  // elements integrated × steps in the growth phase
  bool ok = false;
  fs::path dir;
};

// Mean cap reaction over the growth phase's samples (t > 0) of the run's timeseries.csv.
double mean_cap_reaction(const fs::path& csv) {
  if (!fs::exists(csv)) return NAN;
  double sum = 0;
  int n = 0;
  for (const TimeseriesSample& row : read_timeseries(csv)) {
    if (row.t_sim_s <= 0) continue;
    sum += row.cap_reaction_N;
    ++n;
  }
  return n ? sum / n : NAN;
}

RunResult read_run(const fs::path& dir) {
  RunResult r;
  r.dir = dir;
  const auto summary = read_summary(dir);
  if (!summary) return r;
  const nlohmann::json& j = *summary;
  r.ok = is_finished(j.value("status", ""));
  auto get = [&](const char* k) { return j.contains(k) && j[k].is_number() ? j[k].get<double>() : NAN; };
  r.tip_depth_mm = get("tip_depth_mm");
  r.root_length_mm = get("root_length_mm");
  r.fractal_dimension = get("fractal_dimension");
  if (j.contains("growth")) {
    r.growth_wall_s = j["growth"].value("wall_time_s", NAN);
    r.work_element_steps = j["growth"].value("steps", 0.0) * j.value("particles", 0.0) *
                           j["growth"].value("mean_awake_fraction", 1.0);
  }
  if (j.contains("consolidation")) r.consolidation_wall_s = j["consolidation"].value("wall_time_s", NAN);
  r.cap_reaction_N = mean_cap_reaction(dir / "timeseries.csv");
  return r;
}

struct Stats {
  double mean = NAN, se = NAN;
  int n = 0;
};
// Ensemble mean and its standard error over the finite values (a failed run leaves NaN).
Stats stats(const std::vector<double>& v) {
  std::vector<double> finite;
  for (double x : v)
    if (std::isfinite(x)) finite.push_back(x);
  if (finite.empty()) return {};
  const MeanCi m = mean_ci(finite);
  return {m.mean, m.sd / std::sqrt(double(m.n)), static_cast<int>(m.n)};
}

// |Δ mean| of one quantity in units of the reference's standard error (floored at 1 % of the
// reference mean's magnitude, so a quantity every seed agrees on does not divide by zero).
double z_score(const Stats& c, const Stats& ref) {
  if (!std::isfinite(c.mean) || !std::isfinite(ref.mean)) return std::numeric_limits<double>::infinity();
  const double se = std::max(ref.se, 0.01 * std::abs(ref.mean) + 1e-12);
  return std::abs(c.mean - ref.mean) / se;
}

const char* kQuantities[] = {"tip_depth_mm", "root_length_mm", "fractal_dimension", "cap_reaction_N"};

// Two ensembles of the same configuration with different seeds differ too: each |Δ mean| / SE is
// then |N(0, 2)| (both means carry one SE), and the largest of the four quantities stays below
// this value 95 % of the time. A simulation error below it is indistinguishable from seed noise.
double seed_noise_floor_se(int quantities) {
  const double per_quantity = std::pow(0.95, 1.0 / quantities);
  return std::sqrt(2.0) * gsl_cdf_ugaussian_Pinv(0.5 * (1 + per_quantity));
}

std::vector<double> column(const std::vector<RunResult>& runs, int q) {
  std::vector<double> v;
  for (const auto& r : runs) {
    if (!r.ok) continue;
    v.push_back(q == 0 ? r.tip_depth_mm : q == 1 ? r.root_length_mm : q == 2 ? r.fractal_dimension : r.cap_reaction_N);
  }
  return v;
}

fs::path base_scene_path() { return scene_dir() / "paper_uniform.toml"; }

struct Point {
  std::string group, name, knob, value;
  double cost_s = 0, error_se = 0;
  double work = NAN;  // simulation: median element-steps of growth (independent of machine load)
  std::map<std::string, double> z{};
  bool is_default = false, is_reference = false, failed = false;
  int runs_ok = 0, runs = 0;
};

// ---- analysis knobs on the reference ensemble's final roots ------------------------------------

struct AnalysisConfig {
  std::string name, knob, value;
  double px_per_mm = 10;
  int offsets = 2;
  analysis::FitRangeOptions fit;
  bool is_default = false, is_reference = false;
};

std::vector<AnalysisConfig> analysis_configs(bool quick) {
  std::vector<AnalysisConfig> c;
  const analysis::FitRangeOptions automatic;
  c.push_back({"analysis_reference", "reference", "20 px/mm, 4 offsets", 20, 4, automatic, false, true});
  c.push_back({"analysis_default", "default", "10 px/mm, 2 offsets, automatic range", 10, 2, automatic, true});
  for (double s : quick ? std::vector<double>{2.5, 5} : std::vector<double>{2.5, 4, 5, 7.5, 15})
    c.push_back({"px_per_mm_" + toml_float(s), "render resolution", toml_float(s) + " px/mm", s, 2, automatic});
  for (int o : quick ? std::vector<int>{1, 4} : std::vector<int>{1, 3, 4})
    c.push_back({"offsets_" + std::to_string(o), "grid offsets", std::to_string(o) + " per axis", 10, o, automatic});
  analysis::FitRangeOptions all = automatic;
  all.fixed_min_px = all.smallest_fit_px;
  all.fixed_max_px = 1e9;  // every size of the ladder from 2 px up
  c.push_back({"range_all_sizes", "scale-range rule", "all sizes >= 2 px", 10, 2, all});
  analysis::FitRangeOptions strict = automatic;
  strict.max_local_slope_deviation = 0.05;
  c.push_back({"range_strict", "scale-range rule", "local slopes within 0.05", 10, 2, strict});
  return c;
}

std::vector<Point> analysis_points(const std::vector<RunResult>& ref_runs, bool quick, nlohmann::json& detail) {
  std::vector<Snapshot> roots;
  for (const auto& r : ref_runs)
    if (r.ok) roots.push_back(final_snapshot(r.dir));
  const auto configs = analysis_configs(quick);
  const int repeats = quick ? 1 : 3;  // timing repeats
  std::vector<std::vector<double>> d(configs.size()), len(configs.size());
  std::vector<double> ms(configs.size(), 0);
  for (std::size_t k = 0; k < configs.size(); ++k) {
    const auto& c = configs[k];
    render::RenderOptions ro;
    ro.scale_px_per_mm = c.px_per_mm;
    render::FrameRenderer renderer(ro);
    analysis::AnalysisOptions o;
    o.input = analysis::InputKind::mask;
    o.skeletonize = true;
    o.px_per_mm = c.px_per_mm;
    o.box.counting.offsets_per_axis = c.offsets;
    o.box.fit = c.fit;
    for (const auto& snap : roots) {
      const auto t0 = Clock::now();
      analysis::Analysis a;
      for (int r = 0; r < repeats; ++r) a = analysis::analyze_pixels(renderer.mask(snap), o);
      ms[k] += std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / repeats;
      d[k].push_back(a.measurement.box.has_estimate ? a.measurement.box.fractal_dimension : NAN);
      len[k].push_back(a.measurement.length_px / c.px_per_mm);
    }
  }
  std::vector<Point> pts;
  const Stats dref = stats(d[0]), lref = stats(len[0]);
  detail = nlohmann::json::array();
  for (std::size_t k = 0; k < configs.size(); ++k) {
    const auto& c = configs[k];
    Point p{"analysis", c.name, c.knob, c.value};
    p.cost_s = roots.empty() ? 0 : ms[k] / 1000.0 / double(roots.size());
    p.z["fractal_dimension"] = z_score(stats(d[k]), dref);
    p.z["skeleton_length_mm"] = z_score(stats(len[k]), lref);
    p.error_se = std::max(p.z["fractal_dimension"], p.z["skeleton_length_mm"]);
    p.is_default = c.is_default;
    p.is_reference = c.is_reference;
    p.runs = p.runs_ok = static_cast<int>(roots.size());
    detail.push_back({{"name", c.name}, {"mean_fractal_dimension", stats(d[k]).mean},
                      {"se_fractal_dimension", stats(d[k]).se}, {"mean_skeleton_length_mm", stats(len[k]).mean}});
    pts.push_back(p);
  }
  return pts;
}

nlohmann::json front_summary(std::vector<Point>& pts, const std::string& group) {
  std::vector<CostError> ce;
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (pts[i].group == group && !pts[i].failed) ce.push_back({pts[i].cost_s, pts[i].error_se}), idx.push_back(i);
  const auto front = pareto_front(ce);
  nlohmann::json j;
  j["front"] = nlohmann::json::array();
  for (std::size_t k = 0; k < idx.size(); ++k) {
    auto& p = pts[idx[k]];
    p.z["on_front"] = front[k] ? 1 : 0;
    if (front[k]) j["front"].push_back(p.name);
    if (p.is_default) {
      const FrontDistance fd = distance_to_front(ce, front, k);
      j["default"] = {{"name", p.name}, {"on_front", bool(front[k])}, {"cost_s", p.cost_s}, {"error_se", p.error_se},
                      {"excess_error_se", fd.excess_error}, {"cost_ratio_to_front", fd.cost_ratio}};
    }
  }
  return j;
}

// One configuration's sweep (finished runs reused), its runs read back.
std::vector<RunResult> run_configuration(const SimConfig& c, const fs::path& scene, const Scale& sc, const StudyOptions& o,
                                         std::size_t& reused) {
  const fs::path file = o.out / "sweeps" / (c.name + ".toml");
  std::map<std::string, std::string> overrides;
  for (const auto& [key, value] : sc.base) overrides[key] = value;
  for (const auto& [key, value] : c.set) overrides[key] = value;  // the configuration's own win
  write_sweep_file(file, {"speed-accuracy study, configuration \"" + c.name + "\": the paper's uniform scene at reduced size",
                          c.name, scene, sc.seeds, overrides});
  const SweepPlan plan = load_sweep(file);
  SweepOptions so;
  so.out = o.out / "runs" / c.name;
  // One run at a time with every core, as a user runs one scene: wall times are comparable.
  so.jobs = 1;
  so.threads_per_job = 0;
  so.render = false;
  so.bed_cache_dir = o.bed_cache_dir;
  so.quiet = true;
  const auto ts = Clock::now();
  const SweepOutcome out = run_sweep(plan, so);
  reused += out.skipped;
  std::vector<RunResult> rr;
  for (const auto& run : plan.runs) rr.push_back(read_run(so.out / "runs" / run.id));
  std::fprintf(stderr, "[speed-accuracy] %-22s %zu/%zu runs ok (%.0f s)\n", c.name.c_str(), out.done, out.total,
               std::chrono::duration<double>(Clock::now() - ts).count());
  return rr;
}

// A simulation configuration's cost and its error relative to the reference ensemble.
Point simulation_point(const SimConfig& c, const std::vector<RunResult>& runs, const std::vector<RunResult>& ref) {
  Point p{"simulation", c.name, c.knob, c.value};
  p.is_default = c.is_default;
  p.is_reference = c.is_reference;
  std::vector<double> wall, work;
  for (const auto& r : runs) {
    ++p.runs;
    if (r.ok) ++p.runs_ok, wall.push_back(r.growth_wall_s), work.push_back(r.work_element_steps);
  }
  p.work = median(work);
  p.failed = p.runs_ok < 2;
  // The median: on a shared machine a few runs are slowed by other jobs.
  p.cost_s = median(wall);
  p.error_se = 0;
  for (int q = 0; q < 4; ++q) {
    p.z[kQuantities[q]] = z_score(stats(column(runs, q)), stats(column(ref, q)));
    p.error_se = std::max(p.error_se, p.z[kQuantities[q]]);
  }
  if (p.failed) p.error_se = std::numeric_limits<double>::infinity();
  return p;
}

// The simulation's front with a load-independent cost: element-steps integrated during growth
// (threads do not change it, so they are left out).
nlohmann::json front_by_work(const std::vector<Point>& pts) {
  std::vector<CostError> ce;
  std::vector<std::string> names;
  for (const auto& p : pts)
    if (p.group == "simulation" && !p.failed && p.knob != "threads" && std::isfinite(p.work))
      ce.push_back({p.work, p.error_se}), names.push_back(p.name);
  const auto f = pareto_front(ce);
  nlohmann::json fw = nlohmann::json::array();
  for (std::size_t k = 0; k < f.size(); ++k)
    if (f[k]) fw.push_back(names[k]);
  return fw;
}

// Every point as JSON, and as speed_accuracy.csv's rows into `csv`.
nlohmann::json points_table(const std::vector<Point>& pts, std::ostringstream& csv) {
  nlohmann::json arr = nlohmann::json::array();
  csv << "group,name,knob,value,cost_s,work_element_steps,error_se,on_front,is_default,is_reference,failed,runs_ok,runs";
  for (const char* q : kQuantities) csv << ",z_" << q;
  csv << ",z_skeleton_length_mm\n";
  for (const auto& p : pts) {
    nlohmann::json j{{"group", p.group}, {"name", p.name}, {"knob", p.knob}, {"value", p.value}, {"cost_s", p.cost_s},
                     {"work_element_steps", finite_or_null(p.work)}, {"error_se", finite_or_null(p.error_se)},
                     {"on_front", p.z.count("on_front") && p.z.at("on_front") > 0}, {"is_default", p.is_default},
                     {"is_reference", p.is_reference}, {"failed", p.failed}, {"runs_ok", p.runs_ok}, {"runs", p.runs}};
    std::string value = p.value;
    std::replace(value.begin(), value.end(), ',', ';');
    csv << p.group << ',' << p.name << ',' << p.knob << ',' << value << ',' << toml_float(p.cost_s) << ','
        << (std::isfinite(p.work) ? toml_float(p.work) : "") << ','
        << (std::isfinite(p.error_se) ? toml_float(p.error_se) : "inf") << ',' << (j["on_front"].get<bool>() ? 1 : 0)
        << ',' << p.is_default << ',' << p.is_reference << ',' << p.failed << ',' << p.runs_ok << ',' << p.runs;
    for (const char* q : {"tip_depth_mm", "root_length_mm", "fractal_dimension", "cap_reaction_N", "skeleton_length_mm"}) {
      csv << ',';
      if (p.z.count(q)) {
        csv << (std::isfinite(p.z.at(q)) ? toml_float(p.z.at(q)) : "inf");
        j["z_" + std::string(q)] = finite_or_null(p.z.at(q));
      }
    }
    csv << '\n';
    arr.push_back(j);
  }
  return arr;
}

std::string describe_default(const nlohmann::json& group) {
  if (!group.contains("default")) return "default missing";
  const auto& d = group["default"];
  char b[160];
  std::snprintf(b, sizeof b, "%s (error %.2f SE, excess over front %.2f SE, cost ×%.2f of front)",
                d["on_front"].get<bool>() ? "on the front" : "off the front", d["error_se"].get<double>(),
                d["excess_error_se"].get<double>(), d["cost_ratio_to_front"].get<double>());
  return b;
}

std::string joined(const nlohmann::json& names) {
  std::string s;
  for (const auto& x : names) s += (s.empty() ? "" : ", ") + x.get<std::string>();
  return s;
}

nlohmann::json headline(const nlohmann::json& out, int seeds, double wall_s, std::size_t reused) {
  return nlohmann::json::array(
      {{{"label", "simulation defaults"}, {"value", describe_default(out["simulation"])}},
       {{"label", "seed-noise floor of the simulation error (SE, 95 %)"}, {"value", std::round(100 * seed_noise_floor_se(4)) / 100}},
       {{"label", "simulation Pareto front"}, {"value", joined(out["simulation"]["front"])}},
       {{"label", "simulation Pareto front by work (element-steps)"}, {"value", joined(out["simulation"]["front_by_work"])}},
       {{"label", "analysis defaults"}, {"value", describe_default(out["analysis"])}},
       {{"label", "analysis Pareto front"}, {"value", joined(out["analysis"]["front"])}},
       {{"label", "seeds per configuration"}, {"value", seeds}},
       {{"label", "study wall time (s)"}, {"value", std::round(wall_s)}},
       {{"label", "runs reused from an earlier invocation"}, {"value", reused}}});
}

}  // namespace

void run_speed_accuracy_study(const StudyOptions& o) {
  const auto t0 = Clock::now();
  double load_start[1] = {NAN};
  getloadavg(load_start, 1);
  fs::create_directories(o.out / "sweeps");
  const Scale sc = scale_of(o.quick);
  const fs::path scene = base_scene_path();
  if (!fs::exists(scene)) throw InputError(scene.string() + ": base scene not found (set ROOTDEM_SCENE_DIR)");
  auto configs = sim_configs(o.quick, sc, load_scene(scene));
  std::vector<std::vector<RunResult>> results;
  std::size_t reused = 0;  // runs finished by an earlier invocation (the wall time then excludes them)
  for (auto& c : configs) {
    keep_stable(c, scene, sc.base);
    results.push_back(run_configuration(c, scene, sc, o, reused));
  }
  // Errors relative to the reference ensemble.
  const auto& ref = results[0];
  std::vector<Point> pts;
  for (std::size_t k = 0; k < configs.size(); ++k) pts.push_back(simulation_point(configs[k], results[k], ref));
  nlohmann::json analysis_detail;
  const auto t_an = Clock::now();
  for (auto& p : analysis_points(ref, o.quick, analysis_detail)) pts.push_back(p);
  const double analysis_wall = std::chrono::duration<double>(Clock::now() - t_an).count();

  nlohmann::json out = study_record("speed-accuracy", o.quick, "seeds", sc.seeds, scene, sc.base);
  out["error_definition"] =
      "max over quantities of |mean(config) - mean(reference)| / standard error of the reference ensemble mean "
      "(simulation: tip depth, root length, D, mean cap reaction; analysis: D, skeleton length)";
  out["cost_definition"] =
      "simulation: median growth-phase wall time per run (s); analysis: mean render + analysis time per root (s)";
  out["simulation"] = front_summary(pts, "simulation");
  out["simulation"]["seed_noise_floor_se"] = seed_noise_floor_se(4);
  out["simulation"]["front_by_work"] = front_by_work(pts);
  out["analysis"] = front_summary(pts, "analysis");
  out["analysis"]["per_config"] = analysis_detail;
  std::ostringstream csv;
  out["configs"] = points_table(pts, csv);
  write_file_atomic(o.out / "speed_accuracy.csv", csv.str());
  run_plot_script("study_speed_accuracy.py",
                  {(o.out / "speed_accuracy.csv").string(), toml_float(seed_noise_floor_se(4)),
                   (o.out / "speed_accuracy_simulation_pareto.png").string(),
                   (o.out / "speed_accuracy_analysis_pareto.png").string()});
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  out["wall_time_s"] = wall;
  double load_end[1] = {NAN};
  getloadavg(load_end, 1);
  out["load_average_1min"] = {load_start[0], load_end[0]};  // timings are only as clean as the machine was idle
  out["wall_time_analysis_s"] = analysis_wall;
  out["headline"] = headline(out, sc.seeds, wall, reused);
  out["runs_reused"] = reused;
  write_file_atomic(o.out / "speed_accuracy.json", out.dump(2) + "\n");
  std::printf("speed-accuracy: simulation defaults %s; analysis defaults %s; %.0f s\n",
              describe_default(out["simulation"]).c_str(), describe_default(out["analysis"]).c_str(), wall);
}

}  // namespace rootdem::workflow
