#include "workflow/blowup_probe.hpp"

#include <chrono>
#include <cmath>

#include "common/error.hpp"
#include "sim/runtime_guard.hpp"
#include "sim/soil_generation.hpp"
#include "sim/world.hpp"

namespace rootdem::workflow {

DropResult probe_drop(const SceneDef& scene, double duration_s) {
  const auto t0 = std::chrono::steady_clock::now();
  DropResult r;
  World world(scene);
  place_soil(world, scene, {});
  RuntimeGuard guard(scene.numerics);
  guard.begin_phase(world, "stability probe");
  const auto steps = static_cast<std::uint64_t>(std::llround(duration_s / scene.numerics.dt_s));
  try {
    for (; r.steps < steps; ++r.steps) {
      world.step();
      guard.check(world);
    }
    guard.check_now(world);
  } catch (const SimulationError& e) {
    r.tripped = true;
    r.message = e.what();
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

BlowupSearch find_blowup_dt(SceneDef scene, const std::vector<double>& scan, double duration_s, double rel_tol) {
  const auto t0 = std::chrono::steady_clock::now();
  BlowupSearch s;
  scene.numerics.allow_unstable = true;
  auto probe = [&](double dt) {
    scene.numerics.dt_s = dt;
    const DropResult r = probe_drop(scene, duration_s);
    s.samples.push_back({dt, r.tripped, r.steps, r.wall_time_s});
    return r.tripped;
  };
  double lo = 0, hi = 0;
  for (double dt : scan) {
    if (probe(dt)) {
      hi = dt;
      break;
    }
    lo = dt;
  }
  if (hi > 0 && lo > 0) {
    while (hi / lo > 1 + rel_tol) {
      const double mid = std::sqrt(lo * hi);
      (probe(mid) ? hi : lo) = mid;
    }
  }
  s.stable_dt_s = lo;
  s.blowup_dt_s = hi;
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace rootdem::workflow
