#include "sim/runtime_guard.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.hpp"

namespace rootdem {

void RuntimeGuard::begin_phase(const World& world, std::string phase, double growth_floor_J) {
  phase_ = std::move(phase);
  reference_J_ = world.energy().total();
  supplied_J_ = 0;
  growth_work_J_ = 0;
  growth_floor_J_ = growth_floor_J;
  worst_excess_ = 0;
  last_check_step_ = world.steps();
}

double RuntimeGuard::tolerance_basis_J(double budget) const {
  if (growth_floor_J_ > 0) return std::max(growth_work_J_, growth_floor_J_);
  return std::max(std::fabs(budget), 1e-9);
}

void RuntimeGuard::check(const World& world) {
  if (world.steps() - last_check_step_ < numerics_.guard_every_steps) return;
  check_now(world);
}

std::string RuntimeGuard::describe(const World& world, std::uint32_t i) const {
  const auto& sp = world.species().species();
  std::ostringstream out;
  out << "element " << i << " (" << sp[world.particles().props.species[i]].label << ")";
  return out.str();
}

void RuntimeGuard::fail(const World& world, const std::string& what) const {
  std::ostringstream out;
  out << phase_ << ", step " << world.steps() << " (t = " << world.time_s() << " s, dt = " << world.dt_s()
      << " s): " << what << "; reduce dt_s (see `rootdem check`)";
  throw SimulationError(out.str());
}

void RuntimeGuard::check_now(const World& world) {
  ScopedPhase timed(world.timers(), StepPhase::Guard);
  last_check_step_ = world.steps();
  const auto& s = world.particles().state;
  const auto& p = world.particles().props;
  const auto& box = world.box();
  auto non_finite = [&](std::size_t i) {
    return !std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i]) ||
           !std::isfinite(s.w[i]);
  };
  auto outside = [&](std::size_t i) {
    const double r = p.radius_m[i];
    return s.x[i] < -r || s.x[i] > box.width_m + r || s.y[i] < -r || (box.lid && s.y[i] > box.height_m + r);
  };
  // The first element in index order that fails either test (a parallel minimum: the same element
  // and message whatever the threads).
  const std::size_t n = world.particles().size();
  std::size_t first_bad = n;
  const int threads = n >= numerics_.parallel_min_elements ? world.max_threads() : 1;
#pragma omp parallel for schedule(static) reduction(min : first_bad) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i)
    if (non_finite(i) || outside(i)) first_bad = std::min(first_bad, i);
  if (first_bad < n) {
    const auto i = static_cast<std::uint32_t>(first_bad);
    if (non_finite(i)) fail(world, describe(world, i) + " has a non-finite position or velocity");
    std::ostringstream out;
    out << describe(world, i) << " left the box at (" << s.x[i] * 1e3 << ", " << s.y[i] * 1e3 << ") mm";
    fail(world, out.str());
  }
  const auto worst = world.worst_overlap();
  if (worst.fraction > numerics_.guard_overlap_fraction) {
    std::ostringstream out;
    out << "overlap of " << describe(world, worst.i) << " with "
        << (worst.i == worst.j ? std::string("a wall") : describe(world, worst.j)) << " is "
        << worst.fraction * 100 << " % of the smaller radius (limit " << numerics_.guard_overlap_fraction * 100
        << " %)";
    fail(world, out.str());
  }
  if (root_) {
    const auto rw = root_->worst_soil_overlap(world);
    if (rw.fraction > numerics_.guard_overlap_fraction) {
      std::ostringstream out;
      out << "overlap of root " << describe(world, rw.root) << " with " << describe(world, rw.soil) << " is "
          << rw.fraction * 100 << " % of the smaller radius (limit " << numerics_.guard_overlap_fraction * 100 << " %)";
      fail(world, out.str());
    }
  }
  const double e = world.energy().total();
  const double budget = reference_J_ + supplied_J_;
  const double basis = tolerance_basis_J(budget);
  worst_excess_ = std::max(worst_excess_, (e - budget) / basis);
  const double allowed = budget + numerics_.guard_energy_tolerance * basis;
  if (!(e <= allowed)) {
    std::ostringstream out;
    out << "mechanical energy rose to " << e << " J from " << reference_J_ << " J with " << supplied_J_
        << " J supplied, " << (e - budget) << " J over the budget, more than " << numerics_.guard_energy_tolerance
        << " × " << basis << " J" << (growth_floor_J_ > 0 ? " of growth work" : "")
        << " (energy from no booked source)";
    fail(world, out.str());
  }
  // Dissipation only lowers the energy: tighten the reference to the lowest budget seen.
  if (e < budget) {
    reference_J_ = e;
    supplied_J_ = 0;
  }
}

}  // namespace rootdem
