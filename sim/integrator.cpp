#include "sim/integrator.hpp"

#include <algorithm>

namespace rootdem {

namespace {

template <class Body>
double for_each_max(ElementSet set, Body body) {
  double max_d2 = 0;
  if (!set.index) {
#pragma omp parallel for schedule(static) reduction(max : max_d2) num_threads(set.threads)
    for (std::size_t i = 0; i < set.count; ++i) max_d2 = std::max(max_d2, body(i));
  } else {
#pragma omp parallel for schedule(static) reduction(max : max_d2) num_threads(set.threads)
    for (std::size_t k = 0; k < set.count; ++k) max_d2 = std::max(max_d2, body(set.index[k]));
  }
  return max_d2;
}

}  // namespace

double leapfrog_step(ParticleState& s, const ParticleProps& p, double dt, DisplacementRef ref,
                     ElementSet set) {
  double* __restrict x = s.x.data();
  double* __restrict y = s.y.data();
  double* __restrict vx = s.vx.data();
  double* __restrict vy = s.vy.data();
  double* __restrict w = s.w.data();
  const double* __restrict fx = s.fx.data();
  const double* __restrict fy = s.fy.data();
  const double* __restrict tq = s.torque.data();
  const double* __restrict im = p.inv_mass.data();
  const double* __restrict ii = p.inv_inertia.data();
  const double* __restrict x0 = ref.x_m->data();
  const double* __restrict y0 = ref.y_m->data();
  const std::size_t tracked = ref.tracked;
  return for_each_max(set, [=](std::size_t i) {
    vx[i] += dt * fx[i] * im[i];
    vy[i] += dt * fy[i] * im[i];
    w[i] += dt * tq[i] * ii[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    const double dx = x[i] - x0[i], dy = y[i] - y0[i];
    return i < tracked ? dx * dx + dy * dy : 0.0;
  });
}

double verlet_drift(ParticleState& s, const ParticleProps& p, double dt, DisplacementRef ref,
                    ElementSet set, std::vector<double>& hvx, std::vector<double>& hvy,
                    std::vector<double>& hw) {
  const std::size_t n = s.size();
  hvx.resize(n);
  hvy.resize(n);
  hw.resize(n);
  const double h = 0.5 * dt;
  return for_each_max(set, [&](std::size_t i) {
    const double ax = s.fx[i] * p.inv_mass[i], ay = s.fy[i] * p.inv_mass[i];
    const double aw = s.torque[i] * p.inv_inertia[i];
    hvx[i] = s.vx[i] + h * ax;
    hvy[i] = s.vy[i] + h * ay;
    hw[i] = s.w[i] + h * aw;
    s.x[i] += dt * hvx[i];
    s.y[i] += dt * hvy[i];
    s.vx[i] = hvx[i] + h * ax;
    s.vy[i] = hvy[i] + h * ay;
    s.w[i] = hw[i] + h * aw;
    const double dx = s.x[i] - (*ref.x_m)[i], dy = s.y[i] - (*ref.y_m)[i];
    return i < ref.tracked ? dx * dx + dy * dy : 0.0;
  });
}

void verlet_kick(ParticleState& s, const ParticleProps& p, double dt, ElementSet set,
                 const std::vector<double>& hvx, const std::vector<double>& hvy,
                 const std::vector<double>& hw) {
  const double h = 0.5 * dt;
  for_each_max(set, [&](std::size_t i) {
    s.vx[i] = hvx[i] + h * s.fx[i] * p.inv_mass[i];
    s.vy[i] = hvy[i] + h * s.fy[i] * p.inv_mass[i];
    s.w[i] = hw[i] + h * s.torque[i] * p.inv_inertia[i];
    return 0.0;
  });
}

}  // namespace rootdem
