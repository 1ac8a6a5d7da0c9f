#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <omp.h>

#include "common/error.hpp"
#include "sim/integrator.hpp"

namespace rootdem {

World::World(const SceneDef& scene)
    : scene_(scene),
      species_(build_species_table(scene)),
      dt_s_(scene.numerics.dt_s),
      gravity_y_(-scene.numerics.gravity_m_s2) {
  box_.width_m = scene.box.width_m;
  box_.height_m = scene.box.generation_height_m;
  box_.lid = false;
  // The scene's thread count applies to this world's loops only (num_threads clauses): library code
  // never changes the process's OpenMP settings, which other worlds and the caller may rely on.
  set_threads(static_cast<int>(scene.numerics.threads));
}

void World::set_threads(int threads) {
  max_threads_ = threads > 0 ? threads : omp_get_max_threads();
  threads_ = active_.size() >= scene_.numerics.parallel_min_elements ? max_threads_ : 1;
}

std::uint32_t World::add_soil(double x_m, double y_m, std::uint8_t layer, std::uint8_t size_class) {
  if (particles_.size() != soil_count_)
    throw std::logic_error("soil elements must be added before root elements");
  const auto i = static_cast<std::uint32_t>(particles_.size());
  particles_.resize(i + 1);
  awake_.push_back(1);
  auto& s = particles_.state;
  auto& p = particles_.props;
  s.x[i] = x_m;
  s.y[i] = y_m;
  p.material[i] = layer;
  p.size_class[i] = size_class;
  p.species[i] = species_.soil_species(layer, size_class);
  p.flags[i] = 0;
  particles_.set_disk(i, scene_.soil.radii_m[size_class], scene_.soil.layers[layer].density_kg_m3,
                      scene_.box.thickness_m);
  ++soil_count_;
  rebuild_requested_ = true;
  return i;
}

std::uint32_t World::add_root(double x_m, double y_m, double radius_m, std::uint8_t zone, bool fixed) {
  const auto i = static_cast<std::uint32_t>(particles_.size());
  particles_.resize(i + 1);
  auto& s = particles_.state;
  auto& p = particles_.props;
  s.x[i] = x_m;
  s.y[i] = y_m;
  p.material[i] = species_.root_material();
  p.size_class[i] = zone;
  p.species[i] = species_.root_species(zone, fixed);
  p.flags[i] = kFlagRoot | kFlagNoRotation | (fixed ? kFlagFixed : 0);
  particles_.set_disk(i, radius_m, scene_.root.density_kg_m3, scene_.box.thickness_m);
  // Root elements are not in the soil's Verlet list, so a new one needs no rebuild: extend the
  // per-element bookkeeping and keep it awake.
  awake_.push_back(1);
  walls_.resize(i + 1);
  if (x_at_build_.size() == i) {
    x_at_build_.push_back(x_m);
    y_at_build_.push_back(y_m);
  }
  if (!half_vx_.empty()) {
    half_vx_.resize(i + 1, 0.0);
    half_vy_.resize(i + 1, 0.0);
    half_w_.resize(i + 1, 0.0);
  }
  if (active_.size() == i || !all_awake_) active_.push_back(i);
  return i;
}

void World::remember_positions() {
  x_at_build_ = particles_.state.x;
  y_at_build_ = particles_.state.y;
  max_disp2_ = 0;
  soil_s_since_build_ = 0;
}

void World::refresh_active() {
  active_.clear();
  const std::size_t n = particles_.size();
  awake_.resize(n, 1);
  walls_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!awake_[i]) {
      // A sleeping element is at rest: no velocity that a contact's dashpot could see.
      particles_.state.vx[i] = particles_.state.vy[i] = particles_.state.w[i] = 0;
      continue;
    }
    active_.push_back(i);
  }
  all_awake_ = active_.size() == n;
  threads_ = active_.size() >= scene_.numerics.parallel_min_elements ? max_threads_ : 1;
  refresh_active_pairs();
}

void World::refresh_active_pairs() {
  // Runs of consecutive pairs with an awake side: the list is sorted by lower index and the soil
  // by position, so awake regions give long runs and the kernel stays vectorised over each.
  active_pair_runs_.clear();
  if (all_awake_) return;
  const std::uint32_t n = static_cast<std::uint32_t>(pairs_.pairs());
  for (std::uint32_t k = 0; k < n;) {
    if (!(awake_[pairs_.lower[k]] || awake_[pairs_.partner[k]])) {
      ++k;
      continue;
    }
    const std::uint32_t begin = k;
    while (k < n && (awake_[pairs_.lower[k]] || awake_[pairs_.partner[k]])) ++k;
    active_pair_runs_.push_back({begin, k});
  }
}

void World::rebuild_now() {
  rebuild_requested_ = true;
  maybe_rebuild();
}

double World::adapted_skin() const {
  // Wide enough that the soil's fastest element takes rebuild_target_steps to cross half of it:
  // while a bed falls, rebuilds every other step would cost more than the extra pairs of a wider
  // skin. An element counts with its speed only if it goes somewhere: one that travelled less than a
  // quarter of what its speed would carry it over the list that ends here is rattling in a cage, and
  // counts with the speed of its travel. In a settled bed a few caged disks rattle at up to about
  // 1 m/s and go nowhere; their speed held every element's list at the 0.6 mm ceiling, 3.4 listed
  // pairs per element where the floor's 0.2 mm lists 2.5 (experiments/bench/2026-12-18_skin.md).
  // Free fall from rest travels half of speed × age, landing more: both count with their speed, as
  // before. (A skin sized from the largest displacement alone was tried and not kept: it changed
  // the golden trajectory without a measured gain.)
  const auto& num = scene_.numerics;
  const auto& s = particles_.state;
  const double age_s = rebuilds_ > 0 ? soil_s_since_build_ : 0.0;  // the first list has no history
  constexpr double kCaged = 4.0;  // travel under 1/4 of speed × age: rattling in place
  // Soil added since the last build has no build position yet: it counts with its speed.
  const std::size_t with_history = age_s > 0 ? std::min<std::size_t>(soil_count_, x_at_build_.size()) : 0;
  double v2 = 0;
  for (std::size_t i = 0; i < soil_count_; ++i) {
    if (!awake_[i]) continue;
    double vi2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
    if (i < with_history) {
      const double dx = s.x[i] - x_at_build_[i], dy = s.y[i] - y_at_build_[i];
      const double travel2 = dx * dx + dy * dy;
      if (kCaged * kCaged * travel2 < vi2 * age_s * age_s) vi2 = travel2 / (age_s * age_s);
    }
    v2 = std::max(v2, vi2);
  }
  // The soil moves once per soil step (soil_multiple_ root steps with multi-rate growth).
  const double wanted = 2.0 * std::sqrt(v2) * (dt_s_ * double(soil_multiple_)) * double(num.rebuild_target_steps);
  return std::clamp(wanted, num.skin_m, num.max_skin_m);
}

bool World::rebuild_pending() const {
  // Two elements may approach each other by the sum of their displacements.
  return rebuild_requested_ || 2.0 * std::sqrt(max_disp2_) >= skin_m_;
}

void World::maybe_rebuild() {
  if (!rebuild_pending()) return;
  ScopedPhase timed(timers_, StepPhase::Rebuild);
  const auto& num = scene_.numerics;
  skin_m_ = adapted_skin();
  const double skin = skin_m_;
  const double rmax = *std::max_element(scene_.soil.radii_m.begin(), scene_.soil.radii_m.end());
  grid_.configure(box_.width_m, box_.height_m, 2.0 * rmax + skin);
  if (num.sort_every_rebuilds > 0 && rebuilds_ % num.sort_every_rebuilds == 0 && soil_count_ > 0)
    spatial_sort();
  grid_.bin(particles_.state.x, particles_.state.y, soil_count_);
  build_pair_list(particles_.state, particles_.props, grid_, soil_count_, skin, pairs_, spare_pairs_,
                  soil_count_ >= scene_.numerics.parallel_min_elements ? max_threads_ : 1, &rebuild_scratch_);
  std::swap(pairs_, spare_pairs_);
  remember_positions();
  refresh_active();
  ++rebuilds_;
  rebuild_requested_ = false;
  if (hook_) hook_->on_soil_rebuilt(*this);
}

void World::spatial_sort() {
  // Order soil elements by cell so that contact partners sit close in memory.
  grid_.bin(particles_.state.x, particles_.state.y, soil_count_);
  const auto& order = grid_.items();  // order[k] = old index at new position k
  std::vector<std::uint32_t> new_index(particles_.size());
  std::iota(new_index.begin(), new_index.end(), 0);
  bool identity = true;
  for (std::uint32_t k = 0; k < soil_count_; ++k) {
    new_index[order[k]] = k;
    identity = identity && order[k] == k;
  }
  if (identity) return;
  auto permute = [&](auto& v) {
    if (v.size() < soil_count_) return;
    auto copy = v;
    for (std::uint32_t k = 0; k < soil_count_; ++k) v[k] = copy[order[k]];
  };
  auto& s = particles_.state;
  auto& p = particles_.props;
  permute(s.x); permute(s.y); permute(s.vx); permute(s.vy); permute(s.w);
  permute(s.fx); permute(s.fy); permute(s.torque);
  permute(p.radius_m); permute(p.mass_kg); permute(p.inv_mass); permute(p.inv_inertia);
  permute(p.species); permute(p.material); permute(p.size_class); permute(p.flags);
  permute(half_vx_); permute(half_vy_); permute(half_w_);
  permute(awake_);
  for (auto& h : walls_.shear_N) permute(h);
  permute(walls_.touching);
  pairs_ = permute_pair_history(pairs_, new_index);
  if (hook_) hook_->on_soil_permuted(new_index);
  // The active lists are rebuilt by the caller once the new pair list exists.
}

void World::compute_forces() {
  {
    ScopedPhase timed(timers_, StepPhase::PairKernel);
    compute_pair_forces(dt_s_);
  }
  {
    ScopedPhase timed(timers_, StepPhase::ElementSums);
    sum_element_forces();
  }
  if (hook_) {
    ScopedPhase timed(timers_, StepPhase::HookForces);
    hook_->add_forces(*this);
  }
}

void World::set_soil_step_multiple(std::uint32_t n) {
  if (n < 1) throw std::invalid_argument("soil step multiple must be at least 1");
  if (n > 1 && scene_.numerics.integrator != Integrator::Leapfrog)
    throw std::invalid_argument("multi-rate stepping needs the leapfrog integrator");
  if (!at_soil_step_boundary()) throw std::logic_error("soil step multiple changed in the middle of a soil step");
  soil_multiple_ = n;
  soil_weight_ = 1.0 / double(n);
}

void World::step_multirate() {
  // Needs every element awake: the sleeping bookkeeping works on whole steps of every element.
  if (!all_awake_) throw std::logic_error("multi-rate stepping with sleeping elements");
  auto& s = particles_.state;
  const auto& p = particles_.props;
  const double soil_dt = dt_s_ * double(soil_multiple_);
  const DisplacementRef ref{&x_at_build_, &y_at_build_, soil_count_};
  if (substep_ == 0) {
    // The soil's forces for its next step, at its present positions: soil pairs and walls, with the
    // soil's step for the shear springs. The hook adds the root's push, weighted 1/n, every step.
    maybe_rebuild();
    {
      ScopedPhase timed(timers_, StepPhase::PairKernel);
      compute_pair_forces(soil_dt);
    }
    {
      ScopedPhase timed(timers_, StepPhase::ElementSums);
      sum_element_forces(0, soil_count_, soil_dt);
    }
  }
  // The root's own step: gravity and walls, then the hook's bonds, bending and soil contacts.
  const auto n = static_cast<std::uint32_t>(particles_.size());
  if (root_ids_.size() != n - soil_count_) {  // a new cap since the last step
    root_ids_.resize(n - soil_count_);
    std::iota(root_ids_.begin(), root_ids_.end(), soil_count_);
  }
  sum_element_forces(soil_count_, n, dt_s_);
  if (hook_) {
    ScopedPhase timed(timers_, StepPhase::HookForces);
    hook_->add_forces(*this);
  }
  {
    ScopedPhase timed(timers_, StepPhase::Integration);
    leapfrog_step(s, p, dt_s_, ref, ElementSet{root_ids_.size(), root_ids_.data(), 1});
    if (++substep_ == soil_multiple_) {
      // The soil's step, under its own forces and the mean of the root's push over the n steps.
      max_disp2_ = std::max(max_disp2_, leapfrog_step(s, p, soil_dt, ref, ElementSet{soil_count_, nullptr, threads_}));
      soil_s_since_build_ += soil_dt;
      substep_ = 0;
    }
  }
  time_s_ += dt_s_;
  ++steps_;
  if (hook_) hook_->after_step(*this);
}

void World::step() {
  if (soil_multiple_ > 1) {
    step_multirate();
    return;
  }
  auto& s = particles_.state;
  auto& p = particles_.props;
  auto active_set = [&] { return ElementSet{active_.size(), all_awake_ ? nullptr : active_.data(), threads_}; };
  if (scene_.numerics.integrator == Integrator::Leapfrog) {
    maybe_rebuild();
    compute_forces();
    ScopedPhase timed(timers_, StepPhase::Integration);
    max_disp2_ = std::max(max_disp2_, leapfrog_step(s, p, dt_s_, {&x_at_build_, &y_at_build_, soil_count_}, active_set()));
    soil_s_since_build_ += dt_s_;
  } else {
    if (!forces_valid_) {
      maybe_rebuild();
      compute_forces();
    }
    {
      ScopedPhase timed(timers_, StepPhase::Integration);
      max_disp2_ = std::max(max_disp2_, verlet_drift(s, p, dt_s_, {&x_at_build_, &y_at_build_, soil_count_}, active_set(),
                                                      half_vx_, half_vy_, half_w_));
      soil_s_since_build_ += dt_s_;
    }
    maybe_rebuild();
    compute_forces();
    ScopedPhase timed(timers_, StepPhase::Integration);
    verlet_kick(s, p, dt_s_, active_set(), half_vx_, half_vy_, half_w_);
    forces_valid_ = true;
  }
  time_s_ += dt_s_;
  ++steps_;
  if (hook_) hook_->after_step(*this);
}

}  // namespace rootdem
