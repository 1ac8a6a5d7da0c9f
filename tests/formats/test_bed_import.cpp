// Beds from LAMMPS data files (sim/bed_import.hpp, [bed] from_lammps_data): atoms become the
// scene's soil by radius and mass, a previous root is left out, soil under the new root removed,
// and anything that matches no scene element is refused with its atom id. A bed rootdem settled,
// exported and imported again re-settles with its surface where it was.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "sim/bed_import.hpp"
#include "sim/export_lammps.hpp"
#include "sim/scene_toml.hpp"
#include "sim/simulation.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {
namespace {

LammpsAtom atom(std::int64_t id, double r_m, double rho_2d, double x, double y, double t = 0.01) {
  LammpsAtom a;
  a.id = id;
  a.diameter_m = 2 * r_m;
  a.density_kg_m3 = sphere_density_for_mass(rho_2d * std::numbers::pi * r_m * r_m * t, a.diameter_m);
  a.x_m = x;
  a.y_m = y;
  return a;
}

SceneDef two_layer_scene() {
  SceneDef s = default_scene();
  s.box.width_m = 0.04;
  s.soil.layers = {{"top", 2000.0, 0.5}, {"bottom", 4000.0, 0.5}};
  s.root.n0_x_m = 0.02;
  s.root.n0_y_m = 0.03;
  return s;
}

LammpsData box(double width = 0.04) {
  LammpsData d;
  d.xhi_m = width;
  d.yhi_m = 0.1;
  return d;
}

TEST(BedImport, AtomsBecomeSoilByRadiusAndMass) {
  const SceneDef scene = two_layer_scene();
  LammpsData d = box();
  d.atoms = {atom(1, 1e-3, 2000, 0.005, 0.002), atom(2, 0.3e-3, 4000, 0.010, 0.002),
             atom(3, 0.5e-3, 1074.2, 0.015, 0.002),    // a root element (root density)
             atom(4, 1e-3, 2000, 0.020, 0.0305)};      // where the initial root goes
  d.velocities = {{0.1, 0.2, 0, 0, 0, 3.0}, {}, {}, {}};
  const BedImport b = import_lammps_bed(d, scene, RootModel::initial_disks(scene), "bed.data");
  EXPECT_EQ(b.atoms, 4u);
  EXPECT_EQ(b.root_atoms_skipped, 1u);
  EXPECT_EQ(b.removed_under_root, 1u);
  ASSERT_EQ(b.soil.size(), 2u);
  EXPECT_EQ(b.soil[0].size_class, 0);
  EXPECT_EQ(b.soil[0].layer, 0);
  EXPECT_EQ(b.soil[1].size_class, 2);
  EXPECT_EQ(b.soil[1].layer, 1);
  EXPECT_EQ(b.soil[0].x_m, 0.005);
  EXPECT_EQ(b.soil[0].w_rad_s, 3.0);
  EXPECT_TRUE(b.velocities);
}

void expect_refused(const LammpsData& d, const std::string& reason) {
  try {
    import_lammps_bed(d, two_layer_scene(), {}, "bed.data");
    ADD_FAILURE() << "accepted: " << reason;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(BedImport, AtomsThatMatchNoSceneElementAreRefused) {
  LammpsData d = box();
  d.atoms = {atom(9, 0.7e-3, 2000, 0.01, 0.01)};
  expect_refused(d, "atom 9: radius 0.7 mm matches no");
  d.atoms = {atom(5, 1e-3, 2568.3, 0.01, 0.01)};
  expect_refused(d, "atom 5: mass per disk area 2.5683 g/cm3");
  // The naive density (the disk's ρ in the density column) is a mismatch too: LAMMPS's mass
  // would be 4r/(3t) of the disk's.
  d.atoms = {atom(6, 1e-3, 2000, 0.01, 0.01)};
  d.atoms[0].density_kg_m3 = 2000;
  expect_refused(d, "atom 6: mass per disk area");
  d.atoms = {atom(7, 1e-3, 2000, 0.05, 0.01)};
  expect_refused(d, "atom 7: at (0.05, 0.01) m, outside");
  d = box(0.2);
  d.atoms = {atom(1, 1e-3, 2000, 0.01, 0.01)};
  expect_refused(d, "box x from 0 to 0.2 m, allowed the scene's 0 to 0.04 m");
}

SceneDef small_bed_scene() {
  return load_scene(test::tiny_scene_path(),
                    {parse_override("soil.count=500"), parse_override("consolidation.duration_s=0.3"),
                     parse_override("root.n0_y_mm=20.0"), parse_override("box.generation_height_mm=70.0"),
                     parse_override("growth.duration_s=0.002"), parse_override("output.times_s=[0.0]")});
}

TEST(BedImport, RootdemBedThroughADataFileResettlesInPlace) {
  const auto dir = test::temp_dir("bed_import");
  SimulationObserver quiet;
  Simulation original(small_bed_scene());
  original.prepare_bed({}, quiet);
  const Snapshot settled = original.snapshot();
  write_lammps_data(lammps_data_from_snapshot(settled), dir / "bed.data");

  SceneDef scene = small_bed_scene();
  scene.bed.from_lammps_data = dir / "bed.data";
  scene.bed.resettle_s = 0.01;
  Simulation imported(scene);
  imported.prepare_bed({}, quiet);
  ASSERT_TRUE(imported.bed().imported.has_value());
  const BedImportInfo& info = *imported.bed().imported;
  EXPECT_EQ(info.atoms, settled.disks.size());
  EXPECT_EQ(info.root_atoms_skipped, settled.root_chain.size()) << "the exported root is not soil";
  EXPECT_EQ(info.removed_under_root, 0u) << "the same root position: the bed was settled around it";
  EXPECT_EQ(info.soil, settled.disks.size() - settled.root_chain.size());
  EXPECT_EQ(imported.world().soil_count(), info.soil);
  EXPECT_TRUE(info.velocities);
  EXPECT_EQ(info.resettle_steps, 400u);
  EXPECT_NEAR(info.surface_before_m, original.bed().surface_y_m, 1e-12) << "same grains, same surface";
  // Only the shear springs were lost: a settled bed barely moves when it rebuilds them.
  EXPECT_LT(std::fabs(info.surface_after_m - info.surface_before_m), 0.2e-3);
  EXPECT_LT(info.mean_displacement_m, 0.05e-3);
  EXPECT_GT(info.max_displacement_m, 0.0) << "something moved: re-settling ran";
  imported.grow(quiet);
  EXPECT_EQ(imported.phase(), Phase::Done);
}

}  // namespace
}  // namespace rootdem
