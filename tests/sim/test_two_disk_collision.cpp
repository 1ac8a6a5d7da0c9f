// Head-on collision of two equal disks: the linear spring-dashpot's coefficient of restitution is
// exp(−πζ/√(1−ζ²)) with ζ = C/(2√(m_eff K)), independent of the impact speed.
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

#include "sim/world.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

double restitution(double zeta, double speed) {
  SceneDef scene = test::empty_scene();
  const double r = 1e-3;
  const double m = 2568.3 * std::numbers::pi * r * r * scene.box.thickness_m;
  const double m_eff = m / 2, k = 1000;
  scene.contacts.soil_soil = {k, 0.0, 2 * zeta * std::sqrt(m_eff * k), 0.0, 0.5};
  const double omega = std::sqrt(k / m_eff);
  scene.numerics.dt_s = 2e-3 / omega;  // ~1,500 steps per contact
  World world(scene);
  world.add_soil(0.020, 0.025, 0, 0);
  world.add_soil(0.020 + 2 * r + 1e-5, 0.025, 0, 0);
  auto& s = world.particles().state;
  s.vx[0] = speed / 2;
  s.vx[1] = -speed / 2;
  for (int step = 0; step < 20000 && !(s.vx[1] - s.vx[0] > 0 && s.x[1] - s.x[0] > 2 * r); ++step) world.step();
  return (s.vx[1] - s.vx[0]) / speed;
}

}  // namespace

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, MatchesLinearSpringDashpot) {
  const double zeta = GetParam();
  const double expected = std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta));
  for (double speed : {0.05, 0.2}) EXPECT_NEAR(restitution(zeta, speed), expected, 0.005) << "ζ = " << zeta;
}

INSTANTIATE_TEST_SUITE_P(DampingRatios, Restitution, ::testing::Values(0.0, 0.1, 0.3, 0.6));

TEST(Restitution, ElasticContactConservesEnergy) {
  EXPECT_NEAR(restitution(0.0, 0.1), 1.0, 1e-3);
}

}  // namespace rootdem
