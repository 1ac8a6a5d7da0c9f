#pragma once
// The DEM world: elements, walls, contact detection and the time step. Soil elements occupy indices
// [0, soil_count) and their contacts are found with a Verlet list; elements from soil_count on (the
// root) get their contacts from the root model through a StepHook, so a fast-moving root tip does
// not force rebuilds of the whole bed's list.
//
// Step order (leapfrog): rebuild lists if any element may have moved half a skin, contact forces,
// hooks' forces, integration, hooks' after-step events. Only awake elements are integrated and only
// contacts with an awake side are evaluated (sim/sleep.hpp decides who sleeps).
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/cell_grid.hpp"
#include "sim/pair_list.hpp"
#include "sim/pair_rows.hpp"
#include "sim/particles.hpp"
#include "sim/scene.hpp"
#include "sim/species.hpp"
#include "sim/walls.hpp"
#include "sim/world_timers.hpp"

namespace rootdem {

class World;
class BinaryWriter;
class BinaryReader;

// Extra physics attached to the world (the root model): forces each step and events after it.
class StepHook {
 public:
  virtual ~StepHook() = default;
  virtual void add_forces(World& world) = 0;
  virtual void after_step(World& world) = 0;
  // Called after soil elements were permuted by a spatial re-sort: new_index[old] is the new index.
  virtual void on_soil_permuted(const std::vector<std::uint32_t>& new_index) = 0;
  // Called after the soil's Verlet list was rebuilt (the cell grid is fresh).
  virtual void on_soil_rebuilt(World& world) = 0;
  // Elastic energy held by the hook's own springs and contacts (J), for energy bookkeeping.
  virtual double stored_energy_J(const World& world) const = 0;
};

class World {
 public:
  friend void write_world_state(const World& world, BinaryWriter& out);
  friend void read_world_state(World& world, BinaryReader& in);

  explicit World(const SceneDef& scene);

  // Adds elements; returns the index of the first. Soil must be added before any root element.
  std::uint32_t add_soil(double x_m, double y_m, std::uint8_t layer, std::uint8_t size_class);
  std::uint32_t add_root(double x_m, double y_m, double radius_m, std::uint8_t zone, bool fixed);

  void set_hook(StepHook* hook) { hook_ = hook; }
  // OpenMP threads of this world's loops (0: the process default). May change between steps (a
  // sweep gives a run more threads when another ends): results do not depend on it.
  void set_threads(int threads);
  int max_threads() const { return max_threads_; }
  void step();

  // Structural changes that invalidate the soil's lists (new soil elements, moved walls).
  void request_rebuild() { rebuild_requested_ = true; }

  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  std::uint32_t soil_count() const { return soil_count_; }
  const SpeciesTable& species() const { return species_; }
  const SceneDef& scene() const { return scene_; }
  WallBox& box() { return box_; }
  const WallBox& box() const { return box_; }
  const CellGrid& grid() const { return grid_; }
  const PairList& pairs() const { return pairs_; }
  PairList& pairs() { return pairs_; }
  const WallHistory& wall_history() const { return walls_; }

  // Multi-rate stepping (numerics.growth_soil_step_multiple): with n > 1 the soil advances once
  // every n steps, by n·dt, and the root (the hook's elements) every step. Forces the hook puts on
  // soil elements are weighted by soil_force_weight() = 1/n, so that over the n steps the soil
  // receives exactly the impulse the root does. Needs leapfrog and every element awake.
  void set_soil_step_multiple(std::uint32_t n);
  std::uint32_t soil_step_multiple() const { return soil_multiple_; }
  double soil_force_weight() const { return soil_weight_; }
  // No soil step is half done (checkpoints are taken only here).
  bool at_soil_step_boundary() const { return substep_ == 0; }

  double dt_s() const { return dt_s_; }
  // The Verlet skin of the current soil list (adapted at each rebuild to the fastest-travelling
  // element; a caged disk counts by its travel, not its speed).
  double skin_m() const { return skin_m_; }
  void set_dt(double dt_s) { dt_s_ = dt_s; }
  double time_s() const { return time_s_; }
  void set_time(double t_s) { time_s_ = t_s; }
  std::uint64_t steps() const { return steps_; }
  void set_steps(std::uint64_t s) { steps_ = s; }
  std::uint64_t rebuilds() const { return rebuilds_; }
  // The next step starts with a rebuild: some soil element has moved half a skin since the last
  // one (only then may a touching soil pair be missing from pairs()), or one was requested.
  bool rebuild_pending() const;
  // Gravitational acceleration vector (m/s²); scenes give its magnitude, pointing down (−y).
  double gravity_x() const { return gravity_x_; }
  double gravity_y() const { return gravity_y_; }
  void set_gravity(double gx, double gy) {
    gravity_x_ = gx;
    gravity_y_ = gy;
  }

  // Awake elements (integrated, their contacts evaluated). All elements are awake by default.
  std::vector<std::uint8_t>& awake() { return awake_; }
  const std::vector<std::uint8_t>& awake() const { return awake_; }
  // Call after changing awake(): rebuilds the active lists.
  void refresh_active();
  std::size_t active_count() const { return active_.size(); }

  // Forces of the last step are valid (the Verlet integrator needs a_n before its first drift).
  void invalidate_forces() { forces_valid_ = false; }

  // Energy bookkeeping for the runtime guard and tests (J).
  struct Energy {
    double kinetic_J = 0, gravity_J = 0, elastic_J = 0;
    double total() const { return kinetic_J + gravity_J + elastic_J; }
  };
  Energy energy() const;
  // Largest overlap of a detected contact as a fraction of the smaller radius, and where.
  struct WorstOverlap {
    double fraction = 0;
    std::uint32_t i = 0, j = 0;  // j == i for a wall
  };
  WorstOverlap worst_overlap() const;

  // Per-phase time of the steps (benchmarks enable it; diagnostics may add their own phase).
  StepTimers& timers() const { return timers_; }

  // Forces a neighbour rebuild now (used after loading a state and by tests).
  void rebuild_now();

 private:
  void maybe_rebuild();
  double adapted_skin() const;
  void spatial_sort();
  void compute_pair_forces(double dt);
  void sum_element_forces();
  void sum_element_forces(std::uint32_t first, std::uint32_t last, double dt);
  void element_force(std::uint32_t i, double dt);
  void compute_forces();
  void step_multirate();
  void remember_positions();
  void refresh_active_pairs();

  SceneDef scene_;
  SpeciesTable species_;
  Particles particles_;
  std::uint32_t soil_count_ = 0;
  WallBox box_;
  CellGrid grid_;
  PairList pairs_;
  // The list before the last rebuild, kept for its buffers: the next rebuild writes into them
  // instead of allocating (and page-faulting in) some 4 MB of fresh vectors.
  PairList spare_pairs_;
  PairListScratch rebuild_scratch_;  // the search's working buffers, kept likewise
  PairKinematicRows pair_rows_;  // the pair kernel's packed kinematics (scratch, rebuilt each pass)
  WallHistory walls_;
  StepHook* hook_ = nullptr;

  std::vector<double> x_at_build_, y_at_build_;
  std::vector<double> half_vx_, half_vy_, half_w_;
  std::vector<std::uint8_t> awake_;
  std::vector<std::uint32_t> active_;       // awake elements, all kinds
  struct PairRun {
    std::uint32_t begin, end;
  };
  std::vector<PairRun> active_pair_runs_;  // runs of pairs with an awake side (when some sleep)
  bool all_awake_ = true;
  int max_threads_ = 1;  // threads the world may use
  int threads_ = 1;      // OpenMP threads of this step's loops (1 for small active sets)

  double dt_s_;
  double gravity_x_ = 0, gravity_y_;
  double time_s_ = 0;
  std::uint64_t steps_ = 0;
  std::uint64_t rebuilds_ = 0;
  double max_disp2_ = 0;                      // largest squared soil displacement since the last build
  double soil_s_since_build_ = 0;              // soil time the current list has lasted (s)
  double skin_m_ = 0;
  bool rebuild_requested_ = true;
  bool forces_valid_ = false;
  std::uint32_t soil_multiple_ = 1;  // growth_soil_step_multiple while growing, else 1
  std::uint32_t substep_ = 0;        // root steps taken since the soil's last step
  double soil_weight_ = 1.0;         // 1 / soil_multiple_
  std::vector<std::uint32_t> root_ids_;  // elements [soil_count, size) for the root's own steps
  mutable StepTimers timers_;
};

}  // namespace rootdem
