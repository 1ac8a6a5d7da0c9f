// Forces of one step: detected soil contacts (pair-centric, vectorisable), then per element the sum
// of its pairs, its wall contacts and gravity. Plus the energy and overlap diagnostics.
#include <algorithm>
#include <cmath>

#include <omp.h>

#include "sim/contact_law.hpp"
#include "sim/pair_kernel.hpp"
#include "sim/world.hpp"

namespace rootdem {

namespace {

// Geometry and relative velocity of a pair, shared by the kernel and the diagnostics.
struct PairKinematics {
  double overlap, nx, ny, vn, vt;
};

inline PairKinematics pair_kinematics(const double* x, const double* y, const double* vx, const double* vy,
                                      const double* w, const double* r, std::uint32_t i, std::uint32_t j) {
  const double dx = x[j] - x[i], dy = y[j] - y[i];
  const double d = std::sqrt(dx * dx + dy * dy);
  // Coincident centres (never produced by the model) get a zero normal rather than a NaN.
  const double inv = 1.0 / std::max(d, 1e-300);
  const double nx = dx * inv, ny = dy * inv;
  const double dvx = vx[j] - vx[i], dvy = vy[j] - vy[i];
  return {r[i] + r[j] - d, nx, ny, dvx * nx + dvy * ny,
          -dvx * ny + dvy * nx - (w[i] * r[i] + w[j] * r[j])};
}

}  // namespace

void World::compute_pair_forces(double dt) {
  const auto& s = particles_.state;
  const auto& p = particles_.props;
  PairList& L = pairs_;
  const ContactParams* table = &species_.between(0, 0);
  const std::size_t soil = soil_count_;
  pair_rows_.resize(soil);
  const bool all = all_awake_;
  const std::size_t n = all ? L.pairs() : active_pair_runs_.size();
  const PairRun* act = active_pair_runs_.data();
#pragma omp parallel num_threads(threads_)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    // Every soil row, sleeping ones too: they are partners.
    pack_pair_rows(soil * t / nt, soil * (t + 1) / nt, s, p, pair_rows_);
#pragma omp barrier
    if (all) {
      pair_kernel(n * t / nt, n * (t + 1) / nt, pair_rows_, L, table, dt);
    } else {
      // Some elements sleep: only the runs of pairs with an awake side (each pair is independent,
      // so the dynamic schedule cannot change a result).
#pragma omp for schedule(dynamic, 8)
      for (std::size_t a = 0; a < n; ++a) pair_kernel(act[a].begin, act[a].end, pair_rows_, L, table, dt);
    }
  }
}

// Gravity, the element's soil pairs (as lower and as upper partner) and its wall contacts: the
// force and torque on element i at the end of the pair pass; `dt` advances the walls' shear springs.
[[gnu::always_inline]] inline void World::element_force(std::uint32_t i, double dt) {
  auto& s = particles_.state;
  const auto& p = particles_.props;
  const PairList& L = pairs_;
  const int walls = box_.lid ? 4 : 3;
  const double ri = p.radius_m[i];
  double fx = p.mass_kg[i] * gravity_x_, fy = p.mass_kg[i] * gravity_y_, tq = 0;
  if (i < soil_count_) tq = add_pair_forces(L, i, fx, fy) * ri;
  // Cheap test first: only elements touching a wall, or that touched one last step, go further.
  const double xi = s.x[i], yi = s.y[i];
  const bool near_wall = xi < ri || xi > box_.width_m - ri || yi < ri || (walls == 4 && yi > box_.height_m - ri);
  if (near_wall || walls_.touching[i]) {
    std::uint8_t touching = 0;
    for (int wall = 0; wall < walls; ++wall) {
      const WallPlane plane = wall_plane(box_, wall, xi, yi);
      double& hist = walls_.shear_N[static_cast<std::size_t>(wall)][i];
      const double overlap = ri - plane.distance_m;
      if (overlap <= 0) {
        hist = 0;  // no-tension joint: a released wall contact keeps no shear spring
        continue;
      }
      touching |= static_cast<std::uint8_t>(1u << wall);
      // The wall plays the partner j: immovable, along n = −(inward normal).
      const double nx = -plane.nx, ny = -plane.ny;
      const double dvx = -s.vx[i], dvy = -s.vy[i];
      const double vn = dvx * nx + dvy * ny;
      const double vt = -dvx * ny + dvy * nx - s.w[i] * ri;
      const ContactForce f = voigt_contact(species_.with_wall(p.species[i]), overlap, vn, vt, dt, hist);
      fx += -f.normal_N * nx - f.shear_N * ny;
      fy += -f.normal_N * ny + f.shear_N * nx;
      tq += ri * f.shear_N;
    }
    walls_.touching[i] = touching;
  }
  s.fx[i] = fx;
  s.fy[i] = fy;
  s.torque[i] = tq;
}

void World::sum_element_forces() {
  const bool all = all_awake_;
  const std::size_t count = all ? particles_.size() : active_.size();
  const std::uint32_t* act = active_.data();
  const double dt = dt_s_;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::size_t a = 0; a < count; ++a) element_force(all ? static_cast<std::uint32_t>(a) : act[a], dt);
}

void World::sum_element_forces(std::uint32_t first, std::uint32_t last, double dt) {
  const int threads = last - first >= scene_.numerics.parallel_min_elements ? threads_ : 1;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::uint32_t i = first; i < last; ++i) element_force(i, dt);
}

World::Energy World::energy() const {
  const auto& s = particles_.state;
  const auto& p = particles_.props;
  Energy e;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (p.inv_mass[i] == 0) continue;
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
    const double inertia = p.inv_inertia[i] > 0 ? 1.0 / p.inv_inertia[i] : 0.0;
    e.kinetic_J += 0.5 * p.mass_kg[i] * v2 + 0.5 * inertia * s.w[i] * s.w[i];
    e.gravity_J -= p.mass_kg[i] * (gravity_x_ * s.x[i] + gravity_y_ * s.y[i]);
  }
  const PairList& L = pairs_;
  for (std::size_t k = 0; k < L.pairs(); ++k) {
    const std::uint32_t i = L.lower[k], j = L.partner[k];
    const PairKinematics c = pair_kinematics(s.x.data(), s.y.data(), s.vx.data(), s.vy.data(), s.w.data(),
                                             p.radius_m.data(), i, j);
    if (c.overlap <= 0) continue;
    const ContactParams& cp = species_.between(p.species[i], p.species[j]);
    e.elastic_J += 0.5 * cp.kn_N_m * c.overlap * c.overlap;
    if (cp.ks_N_m > 0) e.elastic_J += 0.5 * L.shear_N[k] * L.shear_N[k] / cp.ks_N_m;
  }
  const int walls = box_.lid ? 4 : 3;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    for (int wall = 0; wall < walls; ++wall) {
      const double overlap = p.radius_m[i] - wall_plane(box_, wall, s.x[i], s.y[i]).distance_m;
      if (overlap <= 0) continue;
      const ContactParams& cp = species_.with_wall(p.species[i]);
      const double hist = walls_.shear_N[static_cast<std::size_t>(wall)][i];
      e.elastic_J += 0.5 * cp.kn_N_m * overlap * overlap;
      if (cp.ks_N_m > 0) e.elastic_J += 0.5 * hist * hist / cp.ks_N_m;
    }
  if (hook_) e.elastic_J += hook_->stored_energy_J(*this);
  return e;
}

World::WorstOverlap World::worst_overlap() const {
  const auto& s = particles_.state;
  const auto& p = particles_.props;
  const PairList& L = pairs_;
  const int walls = box_.lid ? 4 : 3;
  // The first largest overlap in the order pairs, then walls by element (ties keep the earlier):
  // each thread takes a contiguous range, and the ranges are combined in order with the same
  // strict comparison, so the answer does not depend on the number of threads.
  auto better = [](WorstOverlap& best, double frac, std::uint32_t i, std::uint32_t j) {
    if (frac > best.fraction) best = {frac, i, j};
  };
  std::vector<WorstOverlap> pair_best, wall_best;
  const int threads = soil_count_ >= scene_.numerics.parallel_min_elements ? max_threads_ : 1;
#pragma omp parallel num_threads(threads)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
#pragma omp single
    {
      pair_best.assign(nt, WorstOverlap{});
      wall_best.assign(nt, WorstOverlap{});
    }
    WorstOverlap& pb = pair_best[t];
    for (std::size_t k = L.pairs() * t / nt; k < L.pairs() * (t + 1) / nt; ++k) {
      const std::uint32_t i = L.lower[k], j = L.partner[k];
      const double overlap = p.radius_m[i] + p.radius_m[j] - std::hypot(s.x[j] - s.x[i], s.y[j] - s.y[i]);
      better(pb, overlap / std::min(p.radius_m[i], p.radius_m[j]), i, j);
    }
    WorstOverlap& wb = wall_best[t];
    const std::size_t n = particles_.size();
    for (auto i = static_cast<std::uint32_t>(n * t / nt); i < n * (t + 1) / nt; ++i)
      for (int wall = 0; wall < walls; ++wall)
        better(wb, (p.radius_m[i] - wall_plane(box_, wall, s.x[i], s.y[i]).distance_m) / p.radius_m[i], i, i);
  }
  WorstOverlap worst;
  for (const auto& b : pair_best) better(worst, b.fraction, b.i, b.j);
  for (const auto& b : wall_best) better(worst, b.fraction, b.i, b.j);
  return worst;
}

}  // namespace rootdem
