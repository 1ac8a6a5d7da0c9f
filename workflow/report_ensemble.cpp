#include "workflow/report_ensemble.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "workflow/run_summary.hpp"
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
    r.summary = read_summary(r.dir).value_or(nlohmann::json{{"status", "failed"}, {"message", "no readable summary.json"}});
    r.ok = is_finished(r.summary.value("status", ""));
    // A penetrometer run has penetration.csv instead (read by report_penetrometer).
    if (r.ok && fs::exists(r.dir / "timeseries.csv")) r.timeseries = read_timeseries(r.dir / "timeseries.csv");
  }
}

}  // namespace rootdem::workflow
