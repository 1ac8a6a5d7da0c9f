// Phase 1 from a bed settled by another engine ([bed] from_lammps_data): the file's disks become
// the scene's soil (sim/bed_import.hpp), the initial root is placed into the bed, and the bed
// re-settles for [bed] resettle_s in rootdem's box, since the contacts' shear history is lost.
#include <cmath>

#include "sim/bed_import.hpp"
#include "sim/lammps_data.hpp"
#include "sim/simulation.hpp"
#include "sim/soil_generation.hpp"

namespace rootdem {

namespace {

// Follows where each soil element goes when the world re-sorts the soil (World::spatial_sort),
// forwarding every call to the root model, so displacements can be measured per element.
class PermutationTracker final : public StepHook {
 public:
  PermutationTracker(StepHook* inner, std::size_t soil) : inner_(inner), now_(soil) {
    for (std::size_t i = 0; i < soil; ++i) now_[i] = static_cast<std::uint32_t>(i);
  }
  void add_forces(World& w) override {
    if (inner_) inner_->add_forces(w);
  }
  void after_step(World& w) override {
    if (inner_) inner_->after_step(w);
  }
  void on_soil_permuted(const std::vector<std::uint32_t>& new_index) override {
    for (auto& i : now_) i = new_index[i];
    if (inner_) inner_->on_soil_permuted(new_index);
  }
  void on_soil_rebuilt(World& w) override {
    if (inner_) inner_->on_soil_rebuilt(w);
  }
  double stored_energy_J(const World& w) const override { return inner_ ? inner_->stored_energy_J(w) : 0.0; }
  // Current index of the element that had index `original` when tracking began.
  std::uint32_t now(std::size_t original) const { return now_[original]; }

 private:
  StepHook* inner_;
  std::vector<std::uint32_t> now_;
};

}  // namespace

void Simulation::import_bed(SimulationObserver& observer) {
  const auto t0 = std::chrono::steady_clock::now();
  last_progress_ = t0;
  const auto& path = scene_.bed.from_lammps_data;
  const LammpsData data = read_lammps_data(path);
  const std::vector<Disk> root_disks = scene_.root.enabled ? RootModel::initial_disks(scene_) : std::vector<Disk>{};
  const BedImport bed = import_lammps_bed(data, scene_, root_disks, path.string());

  auto& s = world_->particles().state;
  for (const ImportedSoil& d : bed.soil) {
    const std::uint32_t i = world_->add_soil(d.x_m, d.y_m, d.layer, d.size_class);
    s.vx[i] = d.vx_m_s;
    s.vy[i] = d.vy_m_s;
    s.w[i] = d.w_rad_s;
  }
  if (scene_.root.enabled) root_->create_initial_chain(*world_);
  finish_bed();  // the scene's box and lid; the surface as imported

  BedImportInfo info;
  info.file = path;
  info.atoms = bed.atoms;
  info.soil = bed.soil.size();
  info.root_atoms_skipped = bed.root_atoms_skipped;
  info.removed_under_root = bed.removed_under_root;
  info.velocities = bed.velocities;
  info.resettle_s = scene_.bed.resettle_s;
  info.surface_before_m = bed_.surface_y_m;
  const std::vector<double> x0(s.x.begin(), s.x.begin() + world_->soil_count());
  const std::vector<double> y0(s.y.begin(), s.y.begin() + world_->soil_count());

  StepHook* root_hook = scene_.root.enabled ? root_.get() : nullptr;
  PermutationTracker tracker(root_hook, world_->soil_count());
  world_->set_hook(&tracker);
  const std::uint64_t steps = settle(observer, scene_.bed.resettle_s, "re-settling the imported bed");
  world_->set_hook(root_hook);
  finish_bed();
  info.resettle_steps = steps;
  info.surface_after_m = bed_.surface_y_m;
  double sum = 0, worst = 0;
  const std::size_t n = world_->soil_count();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t j = tracker.now(i);
    const double d = std::hypot(s.x[j] - x0[i], s.y[j] - y0[i]);
    sum += d;
    worst = std::max(worst, d);
  }
  info.mean_displacement_m = n ? sum / double(n) : 0.0;
  info.max_displacement_m = worst;
  bed_.imported = info;
  bed_.from_cache = false;
  bed_.steps = steps;
  consolidation_wall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  bed_.wall_time_s = consolidation_wall_s_;
}

}  // namespace rootdem
