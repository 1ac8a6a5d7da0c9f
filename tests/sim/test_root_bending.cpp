// The root's bending term against closed forms, and what the eq. (3) bond shear spring does between
// non-rotating elements (it turns a bond back toward its old direction in the lab frame).
#include <cmath>
#include <gtest/gtest.h>

#include "sim/root_bending_law.hpp"
#include "sim/root_bond_law.hpp"
#include "sim/root_model.hpp"
#include "sim/stability.hpp"
#include "sim/species.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

// Three elements in a vertical line, no soil, no gravity, no growth (the supply limit keeps the
// first new cap far away), bond shear springs off unless asked.
struct Chain3 {
  explicit Chain3(double ei, double ks = 0) : scene(make(ei, ks)), world(scene), root(scene) {
    world.set_hook(&root);
    root.create_initial_chain(world);
    root.start_growth(world);
  }
  static SceneDef make(double ei, double ks) {
    SceneDef s = test::empty_scene();
    s.box.width_m = s.box.height_m = s.box.generation_height_m = 0.05;
    s.root.enabled = true;
    s.root.n0_x_m = 0.025;
    s.root.n0_y_m = 0.04;
    s.root.initial_elements = 3;
    s.root.zone_elements = {4, 5};  // N0 2 mm, then two 1 mm elements
    s.root.supply_limit_m_s = 1e-9;
    s.root.bending_stiffness_N_m2 = ei;
    s.contacts.root_root = {3000, ks, 0, 0, 0};  // no dashpots: forces from positions only
    s.numerics.dt_s = 1e-6;
    return s;
  }
  void hold(std::size_t k) {
    world.particles().props.flags[root.chain()[k]] |= kFlagFixed;
    world.particles().refresh_inverse(root.chain()[k]);
  }
  // Rest length of the bond from element k to element k + 1.
  double bond_rest_length_m(std::size_t k) const {
    const auto& radius = world.particles().props.radius_m;
    return bond_rest_length(radius[root.chain()[k]], radius[root.chain()[k + 1]]);
  }
  // Forces of the current positions: one step of 1e-12 s computes them and moves nothing measurable.
  void forces() {
    world.set_dt(1e-12);
    world.step();
  }
  SceneDef scene;
  World world;
  RootModel root;
};

}  // namespace

TEST(RootBending, ForcesSumToZeroAndHaveNoMoment) {
  const double k = 2.5e-3;
  const double xs[3] = {0.0, 0.4e-3, 0.9e-3}, ys[3] = {0.0, -0.3e-3, -0.2e-3};
  const BendingForces f = bending_forces(k, xs[1] - xs[0], ys[1] - ys[0], xs[2] - xs[1], ys[2] - ys[1]);
  double fx = 0, fy = 0, tz = 0;
  for (int q = 0; q < 3; ++q) {
    fx += f.fx[q];
    fy += f.fy[q];
    tz += xs[q] * f.fy[q] - ys[q] * f.fx[q];
  }
  EXPECT_GT(std::fabs(f.theta_rad), 0.3);
  EXPECT_NEAR(fx, 0, 1e-15);
  EXPECT_NEAR(fy, 0, 1e-15);
  EXPECT_NEAR(tz, 0, 1e-18);
  // The force is −∂U/∂x: compare with a central difference of the energy at the end element.
  const double h = 1e-9;
  auto energy = [&](double x2) {
    return bending_energy(k, turning_angle(xs[1] - xs[0], ys[1] - ys[0], x2 - xs[1], ys[2] - ys[1]));
  };
  EXPECT_NEAR(f.fx[2], -(energy(xs[2] + h) - energy(xs[2] - h)) / (2 * h), 1e-6 * std::fabs(f.fx[2]));
}

TEST(RootBending, EndElementOfAThreeElementChainHasStiffnessEIOverLCubed) {
  // N0 and the middle element held; the cap turned by φ about the middle one at its rest distance L:
  // the only force is the joint's, k_θ·φ / L across the bond, with k_θ = EI / L_rest and
  // L_rest the mean rest length of the two bonds.
  const double ei = 2e-8, phi = 0.05;
  Chain3 c(ei);
  c.hold(1);
  auto& s = c.world.particles().state;
  const auto& ch = c.root.chain();
  const double l01 = c.bond_rest_length_m(0), l12 = c.bond_rest_length_m(1);
  s.x[ch[2]] = s.x[ch[1]] + l12 * std::sin(phi);
  s.y[ch[2]] = s.y[ch[1]] - l12 * std::cos(phi);
  c.forces();
  const double k_theta = ei / (0.5 * (l01 + l12));
  const double expected = k_theta * phi / l12;  // toward the straight line
  EXPECT_NEAR(-(s.fx[ch[2]] * std::cos(phi) + s.fy[ch[2]] * std::sin(phi)), expected, 1e-9 * expected);
  // Small angles: a lateral stiffness EI / (L_rest · L²).
  EXPECT_NEAR(expected / (l12 * std::sin(phi)), ei / (0.5 * (l01 + l12)) / (l12 * l12), 2e-3 * expected / (l12 * phi));
}

TEST(RootBending, MiddleElementWithBothEndsHeldHasStiffnessFourEIOverLCubed) {
  const double ei = 2e-8, delta = 1e-6;
  Chain3 c(ei);
  c.hold(2);
  auto& s = c.world.particles().state;
  const auto& ch = c.root.chain();
  const double l01 = c.bond_rest_length_m(0), l12 = c.bond_rest_length_m(1);
  s.x[ch[1]] += delta;
  c.forces();
  // θ = δ/l01 + δ/l12 (small δ); F = k_θ·θ·(1/l01 + 1/l12).
  const double k_theta = ei / (0.5 * (l01 + l12));
  const double expected = -k_theta * delta * std::pow(1 / l01 + 1 / l12, 2);
  // Bond springs contribute at second order in δ only (the bonds lengthen by δ²/2L).
  EXPECT_NEAR(s.fx[ch[1]], expected, 1e-3 * std::fabs(expected));
}

TEST(RootBending, TheCriticalStepIncludesTheBendingTerm) {
  SceneDef scene = Chain3::make(0, 180);
  scene.contacts.damping = DampingRule::PairCritical;
  scene.root.max_virtual_spring_kn_N_m = 800;  // largest push 800 N/m × 0.617 mm = 0.49 N
  const double soft = predict_stability(scene, build_species_table(scene)).critical_dt_s;
  scene.root.bending_stiffness_N_m2 = 3e-6;
  const StabilityReport stiff = predict_stability(scene, build_species_table(scene));
  EXPECT_LT(stiff.critical_dt_s, 0.5 * soft);
  EXPECT_EQ(stiff.limiting.mode, "bending");
  EXPECT_TRUE(stiff.limiting.root_chain);
  // A 1 mm element (m = 8.44e-6 kg) in a zigzag: k = 16 EI / (L_rest·L²) + 4 k_s, L_rest = 1/3 mm and
  // L the bond under the largest push, shorter by 0.49 N / 3000 N/m.
  const double m = 1074.2 * M_PI * 0.25e-6 * 0.01, l = 1e-3 / 3;
  const double l_pushed = l - 800 * (0.6667e-3 - 0.05e-3) / 3000;
  EXPECT_NEAR(stiff.limiting.omega_rad_s, std::sqrt((16 * 3e-6 / (l * l_pushed * l_pushed) + 4 * 180) / m),
              1e-6 * stiff.limiting.omega_rad_s);
  EXPECT_GT(stiff.bed_critical_dt_s, stiff.critical_dt_s) << "the bed's limit leaves the chain's modes out";
}

TEST(RootBondShear, ShearSpringTurnsARotatedBondBackInTheLabFrame) {
  // Two free elements in vacuum, rotated rigidly: a central bond would keep the pair's angular
  // momentum. The eq. (3) shear spring between non-rotating elements acts on the relative tangential
  // displacement, which for two points is the bond's turn times its length: the couple k_s·L²·φ
  // turns the bond back, and nothing takes the opposite couple.
  for (const double ks : {0.0, 180.0}) {
    SceneDef scene = Chain3::make(0, ks);
    scene.root.initial_elements = 2;
    World world(scene);
    RootModel root(scene);
    world.set_hook(&root);
    root.create_initial_chain(world);
    root.start_growth(world);
    auto& s = world.particles().state;
    const auto& p = world.particles().props;
    world.particles().props.flags[root.chain()[0]] &= static_cast<std::uint8_t>(~kFlagFixed);
    world.particles().refresh_inverse(root.chain()[0]);
    const std::uint32_t a = root.chain()[0], b = root.chain()[1];
    // Spin the pair about its centre of mass at ω.
    const double omega = 10.0;
    const double cx = (p.mass_kg[a] * s.x[a] + p.mass_kg[b] * s.x[b]) / (p.mass_kg[a] + p.mass_kg[b]);
    const double cy = (p.mass_kg[a] * s.y[a] + p.mass_kg[b] * s.y[b]) / (p.mass_kg[a] + p.mass_kg[b]);
    auto angular = [&] {
      double l = 0;
      for (auto i : {a, b}) l += p.mass_kg[i] * ((s.x[i] - cx) * s.vy[i] - (s.y[i] - cy) * s.vx[i]);
      return l;
    };
    for (auto i : {a, b}) {
      s.vx[i] = -omega * (s.y[i] - cy);
      s.vy[i] = omega * (s.x[i] - cx);
    }
    const double l0 = angular();
    double lowest = l0, highest = l0;
    for (int k = 0; k < 2000; ++k) {  // 2 ms: a free pair turns by 20 mrad
      world.step();
      lowest = std::min(lowest, angular());
      highest = std::max(highest, angular());
    }
    const double dir = std::atan2(s.x[b] - s.x[a], -(s.y[b] - s.y[a]));
    if (ks == 0) {
      EXPECT_NEAR(lowest, l0, 1e-3 * l0) << "central forces keep the angular momentum";
      EXPECT_NEAR(highest, l0, 1e-3 * l0);
      EXPECT_NEAR(dir, omega * 2e-3, 1e-4) << "and the pair keeps turning";
    } else {
      EXPECT_LT(lowest, -0.5 * l0) << "the shear couple reverses the pair's spin: nothing takes its reaction";
      // Natural frequency of the turn against the lab frame: k_s·L² on the pair's moment of inertia.
      const double len = std::hypot(s.x[b] - s.x[a], s.y[b] - s.y[a]);
      const double inertia = p.mass_kg[a] * p.mass_kg[b] / (p.mass_kg[a] + p.mass_kg[b]) * len * len;
      const double w_lab = std::sqrt(ks * len * len / inertia);
      EXPECT_GT(w_lab * 2e-3, 1.0) << "the couple acts within the 2 ms watched";
    }
  }
}

}  // namespace rootdem
