// Without work done on it, a damped bed's mechanical energy never rises; without damping or
// friction it is conserved to the integrator's accuracy.
#include <gtest/gtest.h>

#include "sim/soil_generation.hpp"
#include "sim/world.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

SceneDef falling_bed(DampingRule rule) {
  SceneDef s = test::empty_scene();
  s.box.width_m = 0.03;
  s.box.generation_height_m = 0.06;
  s.soil.count = 150;
  s.numerics.gravity_m_s2 = 9.81;
  s.contacts.damping = rule;
  return s;
}

}  // namespace

TEST(Energy, NeverRisesInADampedBed) {
  const SceneDef scene = falling_bed(DampingRule::PairCritical);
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
  SceneDef scene = falling_bed(DampingRule::Table);
  for (auto* c : {&scene.contacts.soil_soil, &scene.contacts.wall_soil}) *c = {c->kn_N_m, 0.0, 0.0, 0.0, 0.0};
  scene.numerics.dt_s = 5e-6;
  World world(scene);
  place_soil(world, scene, {});
  const double e0 = world.energy().total();
  for (int k = 0; k < 20000; ++k) world.step();
  EXPECT_NEAR(world.energy().total(), e0, 2e-3 * e0);
}

}  // namespace rootdem
