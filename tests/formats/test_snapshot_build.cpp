// Forces in snapshots (sim/snapshot_build.hpp) from small worlds with known answers: a pressed
// pair carries K·δ, a disk on the floor K_w·δ, an approaching pair adds its dashpot, a gap carries
// nothing; a growing root's bond and growth-spring forces are the root model's own.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/scene_toml.hpp"
#include "sim/simulation.hpp"
#include "sim/snapshot_build.hpp"
#include "sim/world.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {
namespace {

const SnapshotContact* find(const Snapshot& s, ContactKind kind, std::uint32_t a, std::uint32_t b) {
  for (const auto& c : s.contacts)
    if (c.kind == kind && c.a == a && c.b == b) return &c;
  return nullptr;
}

TEST(SnapshotBuild, PressedPairAndFloorCarryTheSpringForce) {
  SceneDef scene = test::empty_scene();
  World world(scene);
  const double r = scene.soil.radii_m[0];
  const double overlap = 2e-5, floor_overlap = 1e-5;
  world.add_soil(0.020, r - floor_overlap, 0, 0);
  world.add_soil(0.020 + 2 * r - overlap, r - floor_overlap, 0, 0);
  world.add_soil(0.035, 0.025, 0, 0);  // alone, nothing touching
  world.rebuild_now();
  const Snapshot s = make_snapshot(world, nullptr, {0.5, 452.5, 0.01, std::nullopt});
  EXPECT_EQ(s.t_sim_s, 0.5);
  ASSERT_EQ(s.disks.size(), 3u);
  EXPECT_DOUBLE_EQ(s.disks[1].x_mm, (0.020 + 2 * r - overlap) * 1e3);
  EXPECT_NEAR(s.disks[0].mass_kg, scene.soil.layers[0].density_kg_m3 * std::numbers::pi * r * r * scene.box.thickness_m, 1e-15);
  EXPECT_DOUBLE_EQ(s.thickness_mm, scene.box.thickness_m * 1e3);
  const SnapshotContact* pair = find(s, ContactKind::SoilSoil, 0, 1);
  ASSERT_NE(pair, nullptr);
  EXPECT_NEAR(pair->normal_N, scene.contacts.soil_soil.kn_N_m * overlap, 1e-6);
  EXPECT_EQ(pair->shear_N, 0.0f);
  const SnapshotContact* floor0 = find(s, ContactKind::Wall, 0, 2);
  ASSERT_NE(floor0, nullptr);
  EXPECT_NEAR(floor0->normal_N, scene.contacts.wall_soil.kn_N_m * floor_overlap, 1e-6);
  EXPECT_NE(find(s, ContactKind::Wall, 1, 2), nullptr);
  EXPECT_EQ(s.contacts.size(), 3u) << "the lone disk touches nothing";
}

TEST(SnapshotBuild, ApproachingPairAddsItsDashpotAndSpinShowsInShear) {
  SceneDef scene = test::empty_scene();
  World world(scene);
  const double r = scene.soil.radii_m[0];
  const double overlap = 1e-5, v = 0.01;
  world.add_soil(0.020, 0.025, 0, 0);
  world.add_soil(0.020 + 2 * r - overlap, 0.025, 0, 0);
  world.rebuild_now();
  auto& st = world.particles().state;
  st.vx[0] = v;  // closing at v: vn = −v
  const Snapshot s = make_snapshot(world, nullptr, {});
  ASSERT_EQ(s.contacts.size(), 1u);
  const ContactParams& p = world.species().between(world.particles().props.species[0], world.particles().props.species[1]);
  EXPECT_NEAR(s.contacts[0].normal_N, p.kn_N_m * overlap + p.cn_Ns_m * v, 1e-6);
  EXPECT_NEAR(s.disks[0].vx_mm_s, v * 1e3, 1e-4);
  // Disk 1 spinning counter-clockwise: its contact point (on its left side) moves down, along −t
  // for n = +x, t = +y; with no shear history yet only the shear dashpot acts: C_s·v_t.
  st.vx[0] = 0;
  st.w[1] = 2.0;
  const Snapshot spun = make_snapshot(world, nullptr, {});
  const double vt = -(st.w[1] * r);
  EXPECT_NEAR(spun.contacts[0].shear_N, p.cs_Ns_m * vt, 1e-7);
  EXPECT_LT(spun.contacts[0].shear_N, 0.0f);
  EXPECT_FLOAT_EQ(spun.disks[1].spin_rad_s, 2.0f);
}

TEST(SnapshotBuild, SeparatedPairCarriesNoContact) {
  SceneDef scene = test::empty_scene();
  World world(scene);
  const double r = scene.soil.radii_m[0];
  world.add_soil(0.020, 0.025, 0, 0);
  world.add_soil(0.020 + 2 * r + 1e-6, 0.025, 0, 0);  // within the skin, not touching
  world.rebuild_now();
  ASSERT_GT(world.pairs().pairs(), 0u) << "the pair is in the list";
  EXPECT_TRUE(make_snapshot(world, nullptr, {}).contacts.empty());
}

// A short growth on a small bed: the snapshot's bonds are the root model's bond forces, the
// growth spring pushes with k_v·(L0 − d), and root–soil contacts appear where root and soil overlap.
class Recorder : public SimulationObserver {
 public:
  explicit Recorder(const Simulation& sim) : sim_(sim) {}
  void on_output(const Snapshot& s, std::size_t) override {
    snaps.push_back(s);
    bonds.push_back(sim_.root().bond_forces());
    spring.push_back(sim_.root().growth_spring_force_N());
  }
  std::vector<Snapshot> snaps;
  std::vector<std::vector<RootBondForce>> bonds;
  std::vector<double> spring;

 private:
  const Simulation& sim_;
};

TEST(SnapshotBuild, GrowingRootCarriesItsBondAndSpringForces) {
  const SceneDef scene = load_scene(test::tiny_scene_path(),
                                    {parse_override("soil.count=500"), parse_override("consolidation.duration_s=0.08"),
                                     parse_override("root.n0_y_mm=20.0"), parse_override("growth.duration_s=0.004"),
                                     parse_override("output.times_s=[0.0005, 0.001, 0.0015, 0.002, 0.0025, 0.003, 0.0035, 0.004]"),
                                     // A new cap may be made every 10 steps (0.6667 mm per 0.25 ms), and
                                     // the outputs fall on such steps: some snapshots hold a cap made in
                                     // their own step, others a spring still extending.
                                     parse_override("root.supply_limit_mm_s=2666.8"),
                                     parse_override("box.generation_height_mm=70.0")});
  Simulation sim(scene);
  SimulationObserver quiet;
  sim.prepare_bed({}, quiet);
  Recorder rec(sim);
  sim.grow(rec);
  ASSERT_EQ(rec.snaps.size(), 8u);
  std::size_t root_soil = 0, extending = 0, fresh_caps = 0;
  for (std::size_t k = 0; k < rec.snaps.size(); ++k) {
    const Snapshot& s = rec.snaps[k];
    ASSERT_EQ(s.root_bonds.size(), s.root_chain.size());
    for (std::size_t b = 1; b < s.root_chain.size() && b < rec.bonds[k].size(); ++b) {
      EXPECT_EQ(s.root_bonds[b].normal_N, static_cast<float>(rec.bonds[k][b].normal_N));
      EXPECT_EQ(s.root_bonds[b].shear_N, static_cast<float>(rec.bonds[k][b].shear_N));
    }
    EXPECT_EQ(s.growth_spring_force_N, rec.spring[k]);
    if (rec.bonds[k].size() < s.root_chain.size()) ++fresh_caps;
    // The forces are those of the step's force pass, before the drift x += v·Δt; a cap made after
    // it (the chain grew) has not been pushed yet.
    if (s.growth_spring_force_N > 0 && rec.bonds[k].size() == s.root_chain.size()) {
      ++extending;
      const SnapshotDisk& cap = s.disks[s.root_chain.back()];
      const SnapshotDisk& prev = s.disks[s.root_chain[s.root_chain.size() - 2]];
      const double dt = scene.numerics.growth_step_s();  // mm/s · s = mm
      const double dx = (cap.x_mm - cap.vx_mm_s * dt) - (prev.x_mm - prev.vx_mm_s * dt);
      const double dy = (cap.y_mm - cap.vy_mm_s * dt) - (prev.y_mm - prev.vy_mm_s * dt);
      const double d_m = std::hypot(dx, dy) * 1e-3;
      // The spring's stiffness is the scene's until the first stall (0.025 s, after this run).
      const double expected = scene.root.virtual_spring_kn_N_m * (scene.root.spring_natural_length_m - d_m);
      EXPECT_NEAR(s.growth_spring_force_N, expected, 1e-3 * expected + 1e-6);
    }
    // Every root element that overlaps a soil disk has that contact, a cap made in this very step
    // (not yet in the root model's contact list) included.
    std::size_t overlapping = 0, listed = 0;
    for (const std::uint32_t a : s.root_chain)
      for (std::uint32_t b = 0; b < s.disks.size(); ++b) {
        if (s.disks[b].kind != DiskKind::Soil) continue;
        const SnapshotDisk &ra = s.disks[a], &sb = s.disks[b];
        if (std::hypot(ra.x_mm - sb.x_mm, ra.y_mm - sb.y_mm) >= ra.radius_mm + sb.radius_mm) continue;
        ++overlapping;
        for (const auto& c : s.contacts) listed += c.kind == ContactKind::RootSoil && c.a == a && c.b == b;
      }
    EXPECT_EQ(listed, overlapping) << "snapshot " << k;
    for (const auto& c : s.contacts) {
      if (c.kind != ContactKind::RootSoil) continue;
      ++root_soil;
      const SnapshotDisk &a = s.disks[c.a], &b = s.disks[c.b];
      EXPECT_EQ(a.kind, DiskKind::Root);
      EXPECT_EQ(b.kind, DiskKind::Soil);
      EXPECT_LT(std::hypot(a.x_mm - b.x_mm, a.y_mm - b.y_mm), a.radius_mm + b.radius_mm);
    }
  }
  EXPECT_GT(root_soil, 0u) << "the root touches soil";
  EXPECT_GT(extending, 0u) << "a growth spring was extending at an output time";
  EXPECT_GT(fresh_caps, 0u) << "a cap made in the output's own step (no bond force yet)";
}

}  // namespace
}  // namespace rootdem
