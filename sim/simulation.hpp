#pragma once
// One scene run end to end, following the paper's program flow (Fig. 6): generate the soil and
// the initial root, consolidate under gravity (or reuse the cached bed), shorten the box, then grow
// the root for growth.duration_s while recording the time series and snapshots. The run can be
// checkpointed at any step and resumed with a bitwise identical result.
#include <chrono>
#include <optional>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/root_model.hpp"
#include "sim/runtime_guard.hpp"
#include "sim/scene.hpp"
#include "sim/sleep.hpp"
#include "sim/snapshot.hpp"
#include "sim/world.hpp"

namespace rootdem {

// The containers of the bed cache and of checkpoints (common/binary_io): magic and layout version.
// Public so that the fuzz harnesses wrap their payloads as the readers expect.
inline constexpr std::string_view kBedMagic = "RDBED";
inline constexpr std::uint32_t kBedVersion = 3;  // 2: root state with the energy ledger; 3: with its last bond forces
inline constexpr std::string_view kCheckpointMagic = "RDCKPT";
inline constexpr std::uint32_t kCheckpointVersion = 3;  // 3: root state with its last bond forces

struct TimeseriesRow {
  double t_sim_s = 0, t_exp_h = 0;
  double root_length_mm = 0, tip_x_mm = 0, tip_depth_mm = 0;
  double cap_reaction_N = 0;
  std::uint32_t elements = 0;
  // Mean rise of the soil surface over the root (columns within heave_half_width of N0's x) since
  // growth started, mm.
  double surface_heave_mm = 0;
  std::uint32_t stiffenings = 0;     // stall-rule stiffenings so far
  double element_time_s = 0;         // mean creation-to-completion time of the elements completed
                                     // since the previous row (0: none completed)
  double growth_work_J = 0;          // the growth model's gross energy supply so far
};

// Half-width of the soil strip over the root whose surface heave the time series records (m).
inline constexpr double kHeaveHalfWidth_m = 10e-3;

enum class Phase : std::uint8_t { Consolidation = 0, Growth = 1, Done = 2 };

struct Progress {
  Phase phase;
  double t_s, t_end_s;       // phase clock
  double steps_per_s;
  double eta_s;
  std::size_t awake;
};

class SimulationObserver {
 public:
  virtual ~SimulationObserver() = default;
  virtual void on_progress(const Progress&) {}
  virtual void on_output(const Snapshot&, std::size_t /*index*/) {}
  // Called when a checkpoint should be written (the observer knows where).
  virtual void on_checkpoint() {}
};

// A bed imported from another engine's file ([bed] from_lammps_data) and re-settled here.
struct BedImportInfo {
  std::filesystem::path file;
  std::size_t atoms = 0;               // in the file
  std::size_t soil = 0;                // taken in as soil elements
  std::size_t root_atoms_skipped = 0;  // a previous run's root in the file
  std::size_t removed_under_root = 0;  // soil in the way of the scene's initial root
  bool velocities = false;             // the file had velocities and spins
  double resettle_s = 0;
  std::uint64_t resettle_steps = 0;
  double surface_before_m = 0;         // soil surface (median column top) as imported
  double surface_after_m = 0;          // after re-settling
  double mean_displacement_m = 0;      // of the soil elements during re-settling
  double max_displacement_m = 0;
};

struct BedInfo {
  std::optional<BedImportInfo> imported;
  bool from_cache = false;
  std::filesystem::path path;
  double surface_y_m = 0;
  std::optional<double> interface_y_m;
  double wall_time_s = 0;      // of the consolidation (0 when loaded)
  std::uint64_t steps = 0;
};

class Simulation {
 public:
  explicit Simulation(const SceneDef& scene);

  // Phase 1. With a cache directory, a cached bed is loaded or the new one stored.
  void prepare_bed(const std::filesystem::path& bed_cache_dir, SimulationObserver& observer);
  // Steps the prepared bed without growing the root (benchmarks, settling tests).
  void step_bed(std::uint64_t steps);
  // Phase 2 (resumes where a checkpoint left off). Returns when growth.duration_s is reached.
  void grow(SimulationObserver& observer);

  // OpenMP threads of the world's loops from the next step on (results do not depend on it).
  void set_threads(int threads) { world_->set_threads(threads); }

  void save_checkpoint(const std::filesystem::path& path) const;
  // Restores a checkpoint written by a run of the same scene; throws InputError otherwise.
  void load_checkpoint(const std::filesystem::path& path);

  // Hands the prepared bed over to another experiment in the same soil (the penetrometer) with no
  // hook attached; this Simulation cannot be used afterwards.
  std::unique_ptr<World> release_world();

  Snapshot snapshot() const;
  Phase phase() const { return phase_; }
  const SceneDef& scene() const { return scene_; }
  const World& world() const { return *world_; }
  const RootModel& root() const { return *root_; }
  const BedInfo& bed() const { return bed_; }
  const RuntimeGuard& guard() const { return guard_; }
  const std::vector<TimeseriesRow>& timeseries() const { return rows_; }
  double growth_time_s() const;
  std::uint64_t growth_steps() const;
  double growth_wall_time_s() const { return growth_wall_s_; }
  double consolidation_wall_time_s() const { return consolidation_wall_s_; }
  std::uint64_t total_steps() const { return world_->steps(); }
  double mean_awake_fraction() const;
  // Particle-steps actually integrated per second of wall time, over the phases run here.
  double particle_steps_per_s() const;

 private:
  void consolidate(SimulationObserver& observer);
  // Steps the bed for `duration_s` under the runtime guard (phase named `phase` in its reports),
  // counting the element-steps as consolidation work; returns the steps taken.
  std::uint64_t settle(SimulationObserver& observer, double duration_s, const char* phase);
  void import_bed(SimulationObserver& observer);  // sim/simulation_import.cpp
  void finish_bed();
  TimeseriesRow sample();
  void report_progress(SimulationObserver& observer, double t, double t_end, bool force);
  // Top of the soil in each column of the strip over the root (surface heave).
  std::vector<double> strip_column_tops() const;

  SceneDef scene_;
  std::unique_ptr<World> world_;
  std::unique_ptr<RootModel> root_;
  std::unique_ptr<SleepManager> sleep_;
  RuntimeGuard guard_;
  BedInfo bed_;
  Phase phase_ = Phase::Consolidation;

  // Growth bookkeeping (all part of a checkpoint).
  std::uint64_t growth_start_step_ = 0;
  double growth_start_s_ = 0;
  std::vector<std::uint64_t> sample_steps_;   // growth steps at which a time-series row is taken
  std::vector<std::uint64_t> output_steps_;   // growth steps of the scene's output times
  std::size_t next_sample_ = 0, next_output_ = 0;
  std::vector<TimeseriesRow> rows_;
  double supplied_seen_J_ = 0, gross_seen_J_ = 0;
  std::vector<double> strip_tops_at_start_;   // column tops of the strip when growth started
  double growth_wall_s_ = 0, consolidation_wall_s_ = 0;
  double awake_integral_ = 0;                 // Σ awake elements over growth steps
  double consolidation_particle_steps_ = 0;   // element-steps of a consolidation run here

  std::chrono::steady_clock::time_point last_progress_;
  std::uint64_t progress_steps_ = 0;
  double progress_t_ = 0;
  double next_checkpoint_s_ = 0;
};

}  // namespace rootdem
