#pragma once
// One case of the report (uniform or two-layer soil): its scene run over seeds 1..N through the
// sweep runner, into DIR/ensembles/<case>/runs/<id>/. A run's id names its seed and a hash of the
// scene file's text and every override, so a finished run is reused exactly when it would come
// out the same, and a changed scene or --quick never reuses a stale one.
#include <filesystem>
#include "common/json.hpp"
#include <string>
#include <vector>

#include "workflow/run_files.hpp"
#include "workflow/sweep_plan.hpp"

namespace rootdem::workflow {

struct EnsembleRun {
  std::string id;
  std::uint64_t seed = 0;
  std::filesystem::path dir;
  bool reused = false;        // finished before this report started
  bool ok = false;            // summary status ok or stalled
  nlohmann::json summary;
  std::vector<TimeseriesSample> timeseries;
};

struct Ensemble {
  std::string name;           // "uniform" or "two_layer"
  std::filesystem::path scene;
  std::filesystem::path dir;  // DIR/ensembles/<name>
  SweepPlan plan;
  std::vector<EnsembleRun> runs;
  double wall_time_s = 0;     // of running (not reusing) the runs
};

// The plan: seeds 1..seeds with the given overrides (TOML assignments key=value).
Ensemble plan_ensemble(const std::string& name, const std::filesystem::path& scene, int seeds,
                       const std::vector<std::string>& overrides, const std::filesystem::path& report_dir);

struct EnsembleRunOptions {
  int jobs = 0;
  std::string bed_cache;
  bool quiet = false;
};

// Runs what is not finished, then reads every run's summary.json and timeseries.csv.
void run_ensemble(Ensemble& e, const EnsembleRunOptions& o);

}  // namespace rootdem::workflow
