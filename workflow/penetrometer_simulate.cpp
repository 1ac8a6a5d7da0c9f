#include "workflow/penetrometer_simulate.hpp"

#include <chrono>
#include "common/json.hpp"
#include <omp.h>

#include "workflow/penetration_trend.hpp"
#include "workflow/progress_line.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/program_paths.hpp"
#include "sim/bed_cache.hpp"
#include "sim/penetrometer_io.hpp"
#include "sim/penetrometer_run.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

class ProgressObserver : public SimulationObserver {
 public:
  explicit ProgressObserver(ProgressLine& p) : progress_(p) {}
  void on_progress(const Progress& p) override { progress_.update(p); }

 private:
  ProgressLine& progress_;
};

nlohmann::json probe_json(const PenetrometerDef& d) {
  return {{"diameter_mm", d.diameter_m * 1e3},
          {"tip", d.tip == ProbeTip::cone ? "cone" : "flat"},
          {"cone_semi_angle_deg", d.cone_semi_angle_deg},
          {"speed_mm_s", d.speed_m_s * 1e3},
          {"mu", d.mu},
          {"max_depth_mm", d.max_depth_m * 1e3}};
}

}  // namespace

void run_penetrometer_simulate(const SimulateArgs& a, const SceneDef& scene, const std::string& scene_toml,
                               const StabilityReport& stability) {
  if (a.resume) throw InputError("--resume: a penetrometer run is not checkpointed; run it again without --resume");
  const fs::path out = a.out;
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(out);
  for (const char* stale : {"summary.json", "penetration.csv", "timeseries.csv", "root.csv", "root.rsml"}) fs::remove(out / stale);
  write_file_atomic(out / "scene.toml", scene_toml);
  ProgressLine progress(a.quiet);
  ProgressObserver observer(progress);
  const fs::path cache =
      a.bed_cache ? (a.bed_cache_dir.empty() ? default_bed_cache_dir() : fs::path(a.bed_cache_dir)) : fs::path();
  nlohmann::json j;
  j["kind"] = "penetrometer";
  j["scene"] = scene.name;
  j["seed"] = scene.seed;
  j["rootdem_version"] = rootdem_version();
  j["rootdem_commit"] = rootdem_git_commit();
  j["probe"] = probe_json(scene.penetrometer);
  j["dt_s"] = scene.numerics.dt_s;
  j["critical_dt_s"] = stability.critical_dt_s;
  j["gravity_after_consolidation"] = scene.controls.gravity_after_consolidation;
  PenetrationResult r;
  try {
    r = run_penetrometer(scene, cache, observer);
  } catch (const SimulationError& e) {
    progress.finish();
    j["status"] = "failed";
    j["message"] = e.what();
    j["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_file_atomic(out / "summary.json", j.dump(2) + "\n");
    throw;
  }
  progress.finish();
  write_penetration_csv(out / "penetration.csv", r.rows, scene.penetrometer.diameter_m, scene.box.thickness_m);
  const double from = penetration_fit_start_mm(scene.penetrometer.diameter_m * 1e3);
  const auto trend = tip_force_trend(r.rows, from);
  j["status"] = "ok";
  j["probe"]["axis_x_mm"] = r.axis_x_m * 1e3;
  j["tip_depth_mm"] = r.final_tip_depth_mm;
  j["end_reason"] = r.end_reason;
  j["root_length_mm"] = nullptr;
  j["fractal_dimension"] = nullptr;
  j["surface_y_mm"] = r.surface_y_m * 1e3;
  if (r.interface_y_m) j["interface_depth_mm"] = (r.surface_y_m - *r.interface_y_m) * 1e3;
  j["tip_force_trend"] = trend ? nlohmann::json{{"from_depth_mm", from},
                                                {"rows", trend->rows},
                                                {"slope_N_per_mm", trend->slope_N_per_mm},
                                                {"intercept_N", trend->intercept_N},
                                                {"slope_se_N_per_mm", trend->slope_se},
                                                {"r_squared", trend->r_squared}}
                               : nlohmann::json(nullptr);
  j["steps"] = r.total_steps;
  j["penetration_steps"] = r.penetration_steps;
  j["particles"] = r.soil_particles;
  j["threads"] = omp_get_max_threads();
  j["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  j["particle_steps_per_s"] = r.particle_steps_per_s;
  j["consolidation"] = {{"from_cache", r.bed_from_cache}, {"wall_time_s", r.consolidation_wall_s}};
  j["penetration"] = {{"wall_time_s", r.penetration_wall_s}, {"steps", r.penetration_steps}};
  write_file_atomic(out / "summary.json", j.dump(2) + "\n");
}

}  // namespace rootdem::workflow
