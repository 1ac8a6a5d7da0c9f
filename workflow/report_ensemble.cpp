#include "workflow/report_ensemble.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "workflow/sweep_runner.hpp"
#include "workflow/sweep_table.hpp"
#include "common/binary_io.hpp"
#include "common/error.hpp"
#include "sim/scene_toml.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

Ensemble plan_ensemble(const std::string& name, const fs::path& scene, int seeds, const std::vector<std::string>& overrides,
                       const fs::path& report_dir) {
  Ensemble e;
  e.name = name;
  e.scene = fs::absolute(scene);
  e.dir = report_dir / "ensembles" / name;
  e.plan.file = e.scene;
  e.plan.name = name;
  e.plan.scene = e.scene;
  std::string text = file_text(e.scene);
  for (const auto& s : overrides) {
    e.plan.overrides.push_back(parse_override(s));
    text += "\n" + s;
  }
  const auto hash = fnv1a64(text.data(), text.size()) & 0xffffffffull;
  for (int k = 1; k <= seeds; ++k) {
    char id[48];
    std::snprintf(id, sizeof id, "s%d-%08llx", k, static_cast<unsigned long long>(hash));
    e.plan.runs.push_back({id, static_cast<std::uint64_t>(k), {}});
  }
  // Refuse a bad override before anything runs (load_sweep does the same for sweep files).
  load_scene(e.plan.scene, e.plan.assignments(e.plan.runs.front()));
  for (const auto& r : e.plan.runs) {
    EnsembleRun run;
    run.id = r.id;
    run.seed = r.seed;
    run.dir = e.dir / "runs" / r.id;
    e.runs.push_back(run);
  }
  return e;
}

std::vector<TimeseriesSample> read_timeseries(const fs::path& csv) {
  std::vector<TimeseriesSample> rows;
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return rows;
  std::map<std::string, std::size_t> col;
  {
    std::stringstream header(line);
    std::size_t k = 0;
    for (std::string name; std::getline(header, name, ',');) col[name] = k++;
  }
  for (const char* need : {"t_sim_s", "t_exp_h", "root_length_mm", "tip_depth_mm", "cap_reaction_N"})
    if (!col.count(need)) throw InputError(csv.string() + ": no column " + need);
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) v.push_back(c.empty() ? 0.0 : std::stod(c));
    if (v.size() < col.size()) continue;
    rows.push_back({v[col["t_sim_s"]], v[col["t_exp_h"]], v[col["root_length_mm"]], v[col["tip_depth_mm"]],
                    v[col["cap_reaction_N"]]});
  }
  return rows;
}

void run_ensemble(Ensemble& e, const EnsembleRunOptions& o) {
  for (auto& r : e.runs) r.reused = run_state(r.dir) == RunState::Done;
  SweepOptions so;
  so.out = e.dir;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  so.jobs = o.jobs > 0 ? o.jobs : std::min<int>(cores, static_cast<int>(e.runs.size()));
  so.bed_cache_dir = o.bed_cache;
  so.quiet = o.quiet;
  const auto t0 = std::chrono::steady_clock::now();
  run_sweep(e.plan, so);
  e.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto& r : e.runs) {
    std::ifstream in(r.dir / "summary.json");
    try {
      in >> r.summary;
    } catch (const std::exception&) {
      r.summary = {{"status", "failed"}, {"message", "no readable summary.json"}};
    }
    const std::string status = r.summary.value("status", "");
    r.ok = status == "ok" || status == "stalled";
    // A penetrometer run has penetration.csv instead (read by report_penetrometer).
    if (r.ok && fs::exists(r.dir / "timeseries.csv")) r.timeseries = read_timeseries(r.dir / "timeseries.csv");
  }
}

}  // namespace rootdem::workflow
