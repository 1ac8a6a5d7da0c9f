// A disk at rest on the floor, and a disk on an incline (gravity tilted by θ against the floor).
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

#include "sim/world.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

struct IncliningBox {
  SceneDef scene = test::empty_scene();
  IncliningBox() {
    scene.numerics.dt_s = 1e-5;
    scene.contacts.damping = DampingRule::PairCritical;
  }
};

// Settles one 1 mm disk on the floor, then tilts gravity by θ and steps on; the disk must stay
// clear of the side wall (0.04 m away) for the measured acceleration to mean anything.
World incline(double theta, bool rotates, int steps, double* accel = nullptr) {
  IncliningBox set;
  World world(set.scene);
  const std::uint32_t i = world.add_soil(0.010, 1e-3 - 2e-7, 0, 0);
  if (!rotates) {
    world.particles().props.flags[i] |= kFlagNoRotation;
    world.particles().refresh_inverse(i);
  }
  const double g = 9.81;
  // Settle on the floor first, then tilt.
  world.set_gravity(0, -g);
  for (int k = 0; k < 20000; ++k) world.step();
  world.set_gravity(g * std::sin(theta), -g * std::cos(theta));
  const double v0 = world.particles().state.vx[i];
  for (int k = 0; k < steps; ++k) world.step();
  if (accel) *accel = (world.particles().state.vx[i] - v0) / (steps * world.dt_s());
  return world;
}

}  // namespace

TEST(RestingDisk, OverlapIsWeightOverWallStiffness) {
  IncliningBox set;
  set.scene.numerics.gravity_m_s2 = 9.81;
  World world(set.scene);
  world.add_soil(0.010, 1.2e-3, 0, 0);
  for (int k = 0; k < 40000; ++k) world.step();
  const auto& p = world.particles().props;
  const double overlap = p.radius_m[0] - world.particles().state.y[0];
  const double expected = p.mass_kg[0] * 9.81 / set.scene.contacts.wall_soil.kn_N_m;
  EXPECT_NEAR(overlap, expected, 1e-3 * expected);
  EXPECT_NEAR(world.particles().state.vy[0], 0.0, 1e-9);
}

TEST(Incline, NonRotatingDiskSticksBelowFrictionAngle) {
  const double mu = 0.5;  // wall–soil friction of Table 1
  double a = 0;
  incline(std::atan(0.9 * mu), false, 20000, &a);
  EXPECT_NEAR(a, 0.0, 1e-3);
}

TEST(Incline, NonRotatingDiskSlidesAboveFrictionAngle) {
  const double mu = 0.5, theta = std::atan(1.2 * mu), g = 9.81;
  double a = 0;
  incline(theta, false, 5000, &a);
  EXPECT_NEAR(a, g * (std::sin(theta) - mu * std::cos(theta)), 0.01 * g * std::sin(theta));
}

TEST(Incline, RotatingDiskRollsBelowThreeMu) {
  // Rolling without slip needs friction m·g·sinθ/3, available while tanθ ≤ 3μ; then a = (2/3)·g·sinθ.
  const double mu = 0.5, theta = std::atan(2.0 * mu), g = 9.81;
  double a = 0;
  const World world = incline(theta, true, 5000, &a);
  EXPECT_NEAR(a, 2.0 / 3.0 * g * std::sin(theta), 0.01 * g * std::sin(theta));
  const auto& s = world.particles().state;
  EXPECT_NEAR(s.w[0] * world.particles().props.radius_m[0], -s.vx[0], 0.01 * std::fabs(s.vx[0]));
}

TEST(Incline, RotatingDiskSlipsAboveThreeMu) {
  const double mu = 0.5, theta = std::atan(3.6 * mu), g = 9.81;
  double a = 0;
  incline(theta, true, 3000, &a);
  EXPECT_NEAR(a, g * (std::sin(theta) - mu * std::cos(theta)), 0.01 * g * std::sin(theta));
}

}  // namespace rootdem
