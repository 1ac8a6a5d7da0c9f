// Without work done on it, a damped bed's mechanical energy never rises; without damping or
// friction it is conserved to the integrator's accuracy.
#include <gtest/gtest.h>

#include "sim/soil_generation.hpp"
#include "sim/world.hpp"
#include "tests/sim/sim_scenes.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

TEST(Energy, NeverRisesInADampedBed) {
  const SceneDef scene = test::dropped_bed(150, DampingRule::PairCritical);
  World world(scene);
  place_soil(world, scene, {});
  double previous = world.energy().total();
  const double scale = previous;
  for (int block = 0; block < 40; ++block) {
    for (int k = 0; k < 100; ++k) world.step();
    const double e = world.energy().total();
    // Kinetic energy is read from leapfrog's half-step velocities: allow that offset, no more.
    EXPECT_LE(e, previous + 1e-4 * scale) << "block " << block;
    previous = std::min(previous, e);
  }
  EXPECT_LT(world.energy().total(), 0.9 * scale);
}

TEST(Energy, ConservedWithoutDampingOrFriction) {
  SceneDef scene = test::dropped_bed(150, DampingRule::Table);
  for (auto* c : {&scene.contacts.soil_soil, &scene.contacts.wall_soil}) *c = {c->kn_N_m, 0.0, 0.0, 0.0, 0.0};
  scene.numerics.dt_s = 5e-6;
  World world(scene);
  place_soil(world, scene, {});
  const double e0 = world.energy().total();
  for (int k = 0; k < 20000; ++k) world.step();
  EXPECT_NEAR(world.energy().total(), e0, 2e-3 * e0);
}

}  // namespace rootdem
