// The root model on its own: the initial chain, free growth in vacuum (straight, force balance,
// momentum through every new cap and thickening), a stall and a push against a wall (N0 carries
// the reaction), eq. (10)'s spacing, the diameter zones, no rotation.
#include <cmath>
#include <gtest/gtest.h>

#include "sim/root_bond_law.hpp"
#include "sim/root_model.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"
#include "tests/sim/sim_scenes.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

// A root in an empty box: no soil, no gravity, a chain stiff enough to carry its own push.
SceneDef root_only_scene() {
  SceneDef s = test::empty_scene();
  s.box.width_m = 0.05;
  s.box.height_m = 0.10;
  s.box.generation_height_m = 0.10;
  s.root.enabled = true;
  s.root.n0_x_m = 0.025;
  s.root.n0_y_m = 0.09;
  s.contacts.damping = DampingRule::PairCritical;
  s.contacts.root_root.kn_N_m = 3000;
  s.root.virtual_spring_kn_N_m = 500;
  s.root.max_virtual_spring_kn_N_m = 800;
  s.root.bending_stiffness_N_m2 = 1e-8;
  s.numerics.dt_s = 1.25e-5;
  return s;
}

struct Grower {
  explicit Grower(const SceneDef& scene) : world(scene), root(scene) {
    world.set_hook(&root);
    root.create_initial_chain(world);
    root.start_growth(world);
  }
  void run(double seconds) {
    const auto steps = static_cast<long>(std::llround(seconds / world.dt_s()));
    for (long k = 0; k < steps; ++k) world.step();
  }
  void free_origin() {
    world.particles().props.flags[root.chain()[0]] &= static_cast<std::uint8_t>(~kFlagFixed);
    world.particles().refresh_inverse(root.chain()[0]);
  }
  struct Sum {
    double px = 0, py = 0, fx = 0, fy = 0, scale = 0;
  };
  Sum sums() const {
    const auto& s = world.particles().state;
    const auto& p = world.particles().props;
    Sum m;
    for (auto i : root.chain()) {
      m.px += p.mass_kg[i] * s.vx[i];
      m.py += p.mass_kg[i] * s.vy[i];
      m.fx += s.fx[i];
      m.fy += s.fy[i];
      m.scale += p.mass_kg[i] * std::hypot(s.vx[i], s.vy[i]);
    }
    return m;
  }
  World world;
  RootModel root;
};

}  // namespace

TEST(RootModel, InitialChainFollowsPaperFig4) {
  const SceneDef scene = root_only_scene();
  Grower g(scene);
  ASSERT_EQ(g.root.chain().size(), 10u);
  const auto& p = g.world.particles().props;
  // N0 2 mm, the next five 1.5 mm, the four at the cap 1 mm.
  EXPECT_DOUBLE_EQ(p.radius_m[g.root.chain()[0]], 1.0e-3);
  for (int k = 1; k <= 5; ++k) EXPECT_DOUBLE_EQ(p.radius_m[g.root.chain()[k]], 0.75e-3) << k;
  for (int k = 6; k <= 9; ++k) EXPECT_DOUBLE_EQ(p.radius_m[g.root.chain()[k]], 0.5e-3) << k;
  EXPECT_EQ(p.inv_mass[g.root.chain()[0]], 0.0) << "N0 is fixed in space";
  EXPECT_GT(p.inv_mass[g.root.chain()[1]], 0.0);
}

TEST(RootModel, FreeRootInVacuumGrowsStraightWithForceBalanceAndConstantMomentum) {
  // N0 free, no gravity, no soil: every force on the chain is internal, so their sum is zero and the
  // chain's momentum (zero at the start) must stay zero through every new cap and every thickening.
  SceneDef scene = root_only_scene();
  scene.box.height_m = scene.box.generation_height_m = 0.4;  // room to grow both ways without a wall
  scene.root.n0_y_m = 0.25;
  Grower g(scene);
  g.free_origin();
  const double x0 = g.world.particles().state.x[g.root.chain()[0]];
  std::size_t spawns = 0, prev = g.root.chain().size();
  double worst_p = 0, worst_f = 0, scale = 0, worst_x = 0;
  for (int k = 0; k < 2400; ++k) {  // 0.03 s
    g.world.step();
    if (g.root.chain().size() != prev) ++spawns, prev = g.root.chain().size();
    const auto m = g.sums();
    worst_p = std::max({worst_p, std::fabs(m.px), std::fabs(m.py)});
    worst_f = std::max({worst_f, std::fabs(m.fx), std::fabs(m.fy)});
    scale = std::max(scale, m.scale);
    for (auto i : g.root.chain()) worst_x = std::max(worst_x, std::fabs(g.world.particles().state.x[i] - x0));
  }
  ASSERT_GT(spawns, 20u) << "the root grows";
  ASSERT_GT(scale, 1e-7) << "elements move (Σ m|v|, kg m/s)";
  EXPECT_LT(worst_p, 1e-10 * scale) << "momentum of the chain against the largest Σ m|v| seen, kg m/s";
  EXPECT_LT(worst_f, 1e-12) << "sum of the forces on the chain, N";
  EXPECT_LT(worst_x, 1e-12) << "the root stays on its axis";
  EXPECT_GT(g.root.length_m(g.world), 0.01);
  EXPECT_EQ(g.root.stiffenings(), 0u);
}

TEST(RootModel, RootAgainstAWallPushesItWithTheSpringForceAndN0CarriesTheReaction) {
  // N0, one element and the cap above the floor; the new cap is made against the floor, which stops
  // it: the spring pushes the floor, the chain passes the reaction to N0 (fixed). No gravity.
  SceneDef scene = root_only_scene();
  scene.root.initial_elements = 3;
  scene.root.zone_elements = {4, 5};
  const double r_cap = scene.root.zone_diameters_m[0] / 2, r0 = scene.root.zone_diameters_m[2] / 2;
  scene.root.n0_y_m = r_cap + bond_rest_length(r_cap, r_cap) + bond_rest_length(r0, r_cap);
  scene.root.stall_time_s = 10;  // no stiffening during the test
  scene.root.bending_stiffness_N_m2 = 0;
  Grower g(scene);
  g.run(0.05);
  const auto& chain = g.root.chain();
  ASSERT_EQ(chain.size(), 4u) << "one new cap, blocked by the floor";
  const auto& s = g.world.particles().state;
  const auto& p = g.world.particles().props;
  const std::uint32_t cap = chain.back();
  const double spring = g.root.growth_spring_force_N();
  ASSERT_GT(spring, 0.1);
  const double wall = scene.contacts.wall_soil.kn_N_m * (p.radius_m[cap] - s.y[cap]);
  EXPECT_NEAR(wall, spring, 1e-3 * spring) << "the floor's push on the cap is the spring's";
  for (std::size_t k = 1; k < chain.size(); ++k)
    EXPECT_NEAR(g.root.bond_forces()[k].normal_N, spring, 1e-3 * spring) << "bond " << k << " carries the push";
  // N0 is fixed: the force on it is the reaction, pushing it up as hard as the spring pushes down.
  EXPECT_NEAR(s.fy[chain[0]], spring, 1e-3 * spring);
  EXPECT_NEAR(s.fx[chain[0]], 0.0, 1e-9);
}

TEST(RootModel, StallsAgainstAWallAndStiffensAfterTheStallTime) {
  // The cap is made against the floor, whose stiffness beats the spring's at every stage.
  SceneDef scene = root_only_scene();
  scene.root.initial_elements = 2;
  scene.root.n0_y_m = 0.5e-3 + bond_rest_length(1.0e-3, 0.5e-3);
  scene.contacts.root_root.kn_N_m = 2e4;
  scene.numerics.dt_s = 5e-6;
  scene.root.stall_time_s = 0.01;
  scene.root.virtual_spring_kn_N_m = 300;
  scene.root.stiffening_factor = 2.0;
  scene.root.max_virtual_spring_kn_N_m = 1200;  // 300 → 600 → 1200, where the floor still wins
  scene.root.bending_stiffness_N_m2 = 0;
  Grower g(scene);
  std::uint32_t seen = 0;
  std::vector<double> times;
  const double dt = g.world.dt_s();
  for (long k = 0; k < std::lround(0.08 / dt); ++k) {
    g.world.step();
    if (g.root.stiffenings() != seen) {
      seen = g.root.stiffenings();
      times.push_back(g.world.time_s());
    }
  }
  ASSERT_EQ(times.size(), 2u) << "two doublings reach the maximum";
  // Without a supply limit the spring is made at the first step; it stalls for stall_time_s.
  EXPECT_NEAR(times[0], dt + scene.root.stall_time_s, 3 * dt);
  EXPECT_NEAR(times[1] - times[0], scene.root.stall_time_s, 2 * dt);
  EXPECT_EQ(g.root.chain().size(), 3u) << "the blocked element never completes";
  EXPECT_TRUE(g.root.stalled());
}

TEST(RootModel, SupplyLimitSpacesTheNewElements) {
  SceneDef scene = root_only_scene();
  scene.root.supply_limit_m_s = 0.4;
  Grower g(scene);
  EXPECT_NEAR(g.root.spawn_interval_s(), bond_rest_length(1e-3, 1e-3) / 0.4, 1e-15);
  g.run(0.05);
  const double l1 = g.root.length_m(g.world);
  g.run(0.10);
  const double l2 = g.root.length_m(g.world);
  // Within 5 %: bonds carry the push, so a completed element settles a little short of its rest length.
  EXPECT_NEAR((l2 - l1) / 0.10, 0.4, 0.05 * 0.4) << "length rate once the zones behind the cap are mature";
}

TEST(RootModel, BondSettlesAtEquationTenSpacing) {
  SceneDef scene = root_only_scene();
  scene.root.initial_elements = 2;
  scene.root.supply_limit_m_s = 1e-9;  // no new element during the test
  Grower g(scene);
  auto& s = g.world.particles().state;
  const std::uint32_t a = g.root.chain()[0], b = g.root.chain()[1];
  s.y[b] -= 0.2e-3;  // stretched
  g.run(0.05);
  const auto& p = g.world.particles().props;
  const double d = std::hypot(s.x[b] - s.x[a], s.y[b] - s.y[a]);
  EXPECT_NEAR(d, bond_rest_length(p.radius_m[a], p.radius_m[b]), 1e-9);
}

TEST(RootModel, DiameterZonesShiftTowardTheCap) {
  SceneDef scene = root_only_scene();
  scene.root.supply_limit_m_s = 0.4;
  Grower g(scene);
  g.run(0.03);
  const auto& chain = g.root.chain();
  const auto& p = g.world.particles().props;
  ASSERT_GT(chain.size(), 20u);
  const std::size_t n = chain.size();
  // Leave the newest elements time to finish thickening: check completed zones.
  g.run(2 * scene.root.zone_transition_s);
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t from_cap = g.root.chain().size() - 1 - k;
    const double expected = from_cap < 4 ? 0.5e-3 : from_cap < 9 ? 0.75e-3 : 1.0e-3;
    if (from_cap < 4 || from_cap > 10) {
      EXPECT_DOUBLE_EQ(p.radius_m[chain[k]], expected) << "position " << from_cap;
    }
  }
}

TEST(RootModel, NewCapIsPlacedAlongTheLastBond) {
  SceneDef scene = root_only_scene();
  scene.root.supply_limit_m_s = 1e-9;
  Grower g(scene);
  auto& s = g.world.particles().state;
  // Tilt the last bond by 30°; the tip direction follows it (no span rule).
  const auto& chain = g.root.chain();
  const std::uint32_t cap = chain.back(), prev = chain[chain.size() - 2];
  const double d = std::hypot(s.x[cap] - s.x[prev], s.y[cap] - s.y[prev]);
  s.x[cap] = s.x[prev] + d * std::sin(M_PI / 6);
  s.y[cap] = s.y[prev] - d * std::cos(M_PI / 6);
  const auto tip = g.root.tip(g.world);
  EXPECT_NEAR(tip.dir_x, std::sin(M_PI / 6), 1e-12);
  EXPECT_NEAR(tip.dir_y, -std::cos(M_PI / 6), 1e-12);
}

TEST(RootModel, RootElementsNeverRotate) {
  const SceneDef scene = test::short_growth_scene();
  Simulation sim(scene);
  SimulationObserver quiet;
  sim.prepare_bed({}, quiet);
  sim.grow(quiet);
  const auto& s = sim.world().particles().state;
  ASSERT_GT(sim.root().chain().size(), 10u);
  double soil_spin = 0;
  for (std::uint32_t i = 0; i < sim.world().soil_count(); ++i) soil_spin = std::max(soil_spin, std::fabs(s.w[i]));
  EXPECT_GT(soil_spin, 0.0) << "soil grains do spin";
  for (auto i : sim.root().chain()) EXPECT_EQ(s.w[i], 0.0);
  EXPECT_GT(sim.timeseries().back().root_length_mm, sim.timeseries().front().root_length_mm);
}

}  // namespace rootdem
