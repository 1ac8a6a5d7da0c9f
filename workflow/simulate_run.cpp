// One scene run into its run directory: the paper's program flow (consolidate or reuse the bed,
// grow, write the run files), as `rootdem simulate`, `sweep` and `report` run it.
#include <chrono>
#include <fstream>
#include "common/json.hpp"
#include <sstream>

#include "workflow/penetrometer_simulate.hpp"
#include "workflow/progress_line.hpp"
#include "workflow/run_files.hpp"
#include "workflow/run_frames.hpp"
#include "workflow/run_lock.hpp"
#include "workflow/run_summary.hpp"
#include "workflow/scene_stability.hpp"
#include "workflow/simulate_run.hpp"
#include "common/atomic_file.hpp"
#include "common/dir_lock.hpp"
#include "common/error.hpp"
#include "sim/bed_cache.hpp"
#include "sim/scene_toml.hpp"
#include "sim/simulation.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

// The thread count in `path` (one positive integer), or 0 when it is missing or unreadable.
int read_thread_count(const fs::path& path) {
  std::ifstream in(path);
  int n = 0;
  return in >> n && n > 0 && n <= 256 ? n : 0;
}

class SimulateObserver : public SimulationObserver {
 public:
  SimulateObserver(Simulation& sim, RunFrames& frames, ProgressLine& progress, fs::path checkpoint, fs::path threads_file)
      : sim_(sim), frames_(frames), progress_(progress), checkpoint_(std::move(checkpoint)),
        threads_file_(std::move(threads_file)) {}
  void on_progress(const Progress& p) override {
    progress_.update(p);
    if (threads_file_.empty()) return;
    if (const int n = read_thread_count(threads_file_); n > 0) sim_.set_threads(n);
  }
  void on_output(const Snapshot& snap, std::size_t) override { frames_.write(snap); }
  void on_checkpoint() override { sim_.save_checkpoint(checkpoint_); }

 private:
  Simulation& sim_;
  RunFrames& frames_;
  ProgressLine& progress_;
  fs::path checkpoint_;
  fs::path threads_file_;
};

std::string read_text(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string() + ": cannot read (no such file)");
  std::ifstream in(path);
  if (!in) throw EnvironmentError(path.string() + ": cannot read");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

}  // namespace

void run_simulate(const SimulateArgs& a) {
  const fs::path out = a.out;
  const fs::path checkpoint = out / "checkpoint.rdck";
  std::string scene_text, source;
  std::vector<SceneOverride> overrides;
  if (a.resume) {
    if (!fs::exists(out / "scene.toml"))
      throw InputError(out.string() + ": not a run directory to resume (no scene.toml)");
    if (fs::exists(out / "summary.json") && !fs::exists(checkpoint))
      throw InputError(out.string() + ": the run has already finished (summary.json present)");
    source = (out / "scene.toml").string();
    scene_text = read_text(source);
  } else {
    if (a.scene.empty()) throw InputError("simulate needs a scene file (or --resume with --out DIR)");
    source = a.scene;
    scene_text = read_text(a.scene);
    for (const auto& o : a.overrides) overrides.push_back(parse_override(o));
  }
  SceneDef scene = parse_scene_text(scene_text, source, overrides);
  if (a.threads > 0) scene.numerics.threads = static_cast<std::uint32_t>(a.threads);
  if (!a.threads_file.empty())
    if (const int n = read_thread_count(a.threads_file); n > 0) scene.numerics.threads = static_cast<std::uint32_t>(n);
  if (a.allow_unstable) scene.numerics.allow_unstable = true;
  const StabilityReport stability = scene_stability(scene);
  if (!scene.numerics.allow_unstable) require_stable(scene, stability);

  if (scene.kind == SceneKind::penetrometer) {
    run_penetrometer_simulate(a, scene, scene_text_with_overrides(scene_text, source, overrides), stability);
    return;
  }

  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(scene);
  // One writer per run directory: a second `simulate` on it is refused (exit status 3).
  const DirectoryLock lock = lock_run_directory(out);
  remove_stale_temps(out, true);  // what a killed run left half-written
  if (a.resume && fs::exists(checkpoint)) {
    sim.load_checkpoint(checkpoint);
  } else {
    // A fresh run: the effective scene is kept beside the results, stale results are removed.
    for (const char* stale : {"summary.json", "timeseries.csv", "root.csv", "root.rsml", "checkpoint.rdck"})
      fs::remove(out / stale);
    fs::remove_all(out / "frames");
    fs::remove_all(out / "snapshots");
    write_file_atomic(out / "scene.toml", scene_text_with_overrides(scene_text, source, overrides));
  }
  RunFrames frames(out, a.render && scene.output.render, a.scale_px_per_mm > 0 ? a.scale_px_per_mm : scene.output.scale_px_per_mm);
  ProgressLine progress(a.quiet);
  SimulateObserver observer(sim, frames, progress, checkpoint, a.threads_file);
  RunStatus status;
  try {
    if (sim.phase() == Phase::Consolidation) {
      const fs::path cache =
          a.bed_cache ? (a.bed_cache_dir.empty() ? default_bed_cache_dir() : fs::path(a.bed_cache_dir)) : fs::path();
      if (!cache.empty()) remove_stale_temps(cache);  // beds a killed run left half-written (shared: live writers' kept)
      sim.prepare_bed(cache, observer);
    }
    sim.grow(observer);
  } catch (const SimulationError& e) {
    progress.finish();
    status = {"failed", e.what()};
    write_summary(out, sim, stability, frames, status, std::chrono::steady_clock::now() - t0);
    throw;
  }
  progress.finish();
  const Snapshot final_state = sim.snapshot();
  write_timeseries_csv(out / "timeseries.csv", sim.timeseries());
  if (scene.root.enabled) {
    write_root_csv(out / "root.csv", final_state);
    write_root_rsml(out / "root.rsml", final_state, scene.name);
  }
  status = finished_status(sim);
  write_summary(out, sim, stability, frames, status, std::chrono::steady_clock::now() - t0);
  fs::remove(checkpoint);
  // A process killed before this run resumed may have died only after the sweep at its start
  // (its temporaries were then kept as a live writer's); by now it is gone.
  remove_stale_temps(out, true);
}

}  // namespace rootdem::workflow
