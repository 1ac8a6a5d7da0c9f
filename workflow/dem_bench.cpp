#include "workflow/dem_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>

#include "sim/bed_cache.hpp"
#include "sim/scene_toml.hpp"
#include "sim/simulation.hpp"
#include "sim/world_observables.hpp"
#include "workflow/machine_info.hpp"
#include "workflow/progress_line.hpp"
#include "workflow/scene_stability.hpp"

namespace rootdem::workflow {

namespace {

class QuietObserver : public SimulationObserver {
 public:
  explicit QuietObserver(ProgressLine& p) : progress_(p) {}
  void on_progress(const Progress& p) override { progress_.update(p); }

 private:
  ProgressLine& progress_;
};

// Per-phase time of a world's steps, per particle-step, with the counts that set each phase's work.
nlohmann::json phase_breakdown(const World& world, double wall_s, double particle_steps) {
  const StepTimers& t = world.timers();
  nlohmann::json j;
  double wall_sum = 0, cpu_sum = 0;
  for (std::size_t k = 0; k < t.wall_s.size(); ++k) {
    const auto phase = static_cast<StepPhase>(k);
    j[std::string(step_phase_name(phase))] = {{"wall_s", t.wall_s[k]}, {"cpu_s", t.cpu_s[k]}, {"calls", t.calls[k]},
                                              {"wall_ns_per_particle_step", 1e9 * t.wall_s[k] / particle_steps}};
    wall_sum += t.wall_s[k];
    cpu_sum += t.cpu_s[k];
  }
  j["other"] = {{"wall_s", wall_s - wall_sum}, {"wall_ns_per_particle_step", 1e9 * (wall_s - wall_sum) / particle_steps}};
  j["total"] = {{"wall_s", wall_s}, {"cpu_s_phases", cpu_sum}, {"wall_ns_per_particle_step", 1e9 * wall_s / particle_steps}};
  return j;
}

// What the pair kernel works on at the end of a run: listed pairs, those in contact, per element.
nlohmann::json pair_counts(const World& world) {
  const auto& s = world.particles().state;
  const auto& p = world.particles().props;
  const PairList& L = world.pairs();
  std::size_t touching = 0;
  for (std::size_t k = 0; k < L.pairs(); ++k) {
    const std::uint32_t i = L.lower[k], j = L.partner[k];
    const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], r = p.radius_m[i] + p.radius_m[j];
    touching += dx * dx + dy * dy < r * r;
  }
  const double n = double(world.soil_count());
  // Speeds of the soil elements: the fastest sets the skin and the rebuild rate, the bulk the pairs.
  std::vector<double> speed;
  for (std::uint32_t i = 0; i < world.soil_count(); ++i) speed.push_back(std::hypot(s.vx[i], s.vy[i]));
  std::sort(speed.begin(), speed.end());
  auto at = [&](double q) { return speed.empty() ? 0.0 : speed[std::min(speed.size() - 1, std::size_t(q * double(speed.size())))]; };
  nlohmann::json speeds = {{"p50", at(0.5)}, {"p90", at(0.9)}, {"p99", at(0.99)}, {"p999", at(0.999)}, {"max", at(1.0)}};
  return {{"soil_speed_m_s", speeds}, {"listed_pairs", L.pairs()}, {"touching_pairs", touching}, {"listed_per_element", double(L.pairs()) / n},
          {"touching_per_element", double(touching) / n}, {"skin_mm", world.skin_m() * 1e3}, {"rebuilds", world.rebuilds()}};
}

// A consolidation from scratch: the cache is never read here, only written when it holds no bed
// for this scene yet (the settled-bed measure then reuses it).
void time_consolidation(const SceneDef& scene, const std::filesystem::path& cache, QuietObserver& observer,
                        ProgressLine& progress, nlohmann::json& j) {
  Simulation fresh(scene);
  fresh.world().timers().enabled = true;
  fresh.prepare_bed(std::filesystem::exists(bed_path(cache, scene)) ? std::filesystem::path{} : cache, observer);
  progress.finish();
  j["consolidation_wall_s"] = fresh.consolidation_wall_time_s();
  j["consolidation_steps"] = fresh.bed().steps;
  j["consolidation_particle_steps_per_s"] = fresh.particle_steps_per_s();
  j["consolidation_phases"] = phase_breakdown(fresh.world(), fresh.consolidation_wall_time_s(),
                                              double(fresh.world().particles().size()) * double(fresh.bed().steps));
}

// The bed as prepared (before the timed steps): what a shorter or faster consolidation must keep.
nlohmann::json bed_figures(const Simulation& sim, const SceneDef& scene) {
  const BedObservables b = bed_observables(sim.world(), sim.bed().surface_y_m);
  nlohmann::json bed = {{"surface_mm", b.surface_mm}, {"packing_fraction", b.packing_fraction},
                        {"coordination_number", b.coordination_number}, {"mean_normal_force_N", b.mean_normal_force_N},
                        {"p90_normal_force_N", b.p90_normal_force_N}, {"kinetic_energy_J", b.kinetic_energy_J},
                        {"p99_speed_m_s", b.p99_speed_m_s}, {"window_elements", b.window_elements},
                        {"consolidation_s", scene.consolidation.duration_s}, {"seed", scene.seed}};
  if (!sim.bed().from_cache) bed["consolidation_wall_s"] = sim.consolidation_wall_time_s();
  return bed;
}

// The growth phase of the scene on the same bed (growth.duration_s, settable with --set).
nlohmann::json time_growth(const SceneDef& scene, const std::filesystem::path& cache, QuietObserver& observer,
                           ProgressLine& progress) {
  Simulation grower(scene);
  grower.prepare_bed(cache, observer);
  grower.world().timers().enabled = true;
  grower.grow(observer);
  progress.finish();
  const double steps = double(grower.growth_steps());
  return {{"wall_s", grower.growth_wall_time_s()}, {"steps", grower.growth_steps()},
          {"mean_awake_fraction", grower.mean_awake_fraction()},
          {"phases", phase_breakdown(grower.world(), grower.growth_wall_time_s(),
                                     double(grower.world().particles().size()) * steps)}};
}

std::string utc_date_now() {
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return date;
}

}  // namespace

nlohmann::json run_dem_bench(const DemBenchOptions& a) {
  std::vector<SceneOverride> overrides;
  for (const auto& o : a.overrides) overrides.push_back(parse_override(o));
  // The built-in paper scene is an empty scene file: every key at its default, overrides applied.
  SceneDef scene = a.scene.empty() ? parse_scene_text("", "built-in paper scene", overrides) : load_scene(a.scene, overrides);
  if (a.threads > 0) scene.numerics.threads = static_cast<std::uint32_t>(a.threads);
  require_stable(scene, scene_stability(scene));
  ProgressLine progress(a.quiet);
  QuietObserver observer(progress);
  const std::filesystem::path cache = a.bed_cache_dir.empty() ? default_bed_cache_dir() : std::filesystem::path(a.bed_cache_dir);

  nlohmann::json j;
  if (a.consolidation) time_consolidation(scene, cache, observer, progress, j);
  Simulation sim(scene);
  sim.prepare_bed(cache, observer);
  progress.finish();
  j["bed"] = bed_figures(sim, scene);
  sim.world().timers().reset();
  sim.world().timers().enabled = true;
  const std::uint64_t rebuilds_before = sim.world().rebuilds();
  const auto t0 = std::chrono::steady_clock::now();
  sim.step_bed(a.steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double n = double(sim.world().particles().size());
  j["phases"] = phase_breakdown(sim.world(), wall, n * double(a.steps));
  j["pairs"] = pair_counts(sim.world());
  j["pairs"]["rebuilds"] = sim.world().rebuilds() - rebuilds_before;
  if (a.growth) j["growth"] = time_growth(scene, cache, observer, progress);

  j["particle_steps_per_s"] = n * double(a.steps) / wall;
  j["wall_time_s"] = wall;
  j["steps"] = a.steps;
  j["particles"] = sim.world().particles().size();
  j["threads"] = sim.world().max_threads();
  j["dt_s"] = scene.numerics.dt_s;
  j["damping"] = damping_name(scene.contacts.damping);
  j["integrator"] = integrator_name(scene.numerics.integrator);
  j["scene"] = scene.source.string();
  j["bed_from_cache"] = sim.bed().from_cache;
  j["machine"] = machine_info();
  j["peak_rss_mb"] = peak_rss_mb();
  j["date"] = utc_date_now();
  return j;
}

}  // namespace rootdem::workflow
