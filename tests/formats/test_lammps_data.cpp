// LAMMPS data files (sim/lammps_data.hpp, sim/export_lammps.hpp): the writer's numbers come back
// bit for bit, the density column gives LAMMPS's 4/3·π·r³ the rootdem disk mass, and files the
// reader cannot take exactly are refused with the line that breaks them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "sim/export_lammps.hpp"
#include "sim/lammps_data.hpp"

namespace rootdem {
namespace {

Snapshot bed_snapshot() {
  Snapshot s;
  s.box_width_mm = 200;
  s.box_height_mm = 250;
  s.thickness_mm = 10;
  s.t_sim_s = 0.05;
  const double radii[3] = {1.0, 0.5, 0.3};
  for (int i = 0; i < 30; ++i) {
    SnapshotDisk d;
    d.size_class = static_cast<std::uint8_t>(i % 3);
    d.layer = static_cast<std::uint8_t>(i < 15 ? 0 : 1);
    d.radius_mm = radii[d.size_class];
    d.x_mm = 3.0 + 6.1 * i + std::ldexp(1.0, -40) * i;
    d.y_mm = 100.0 / 3.0 + 0.01 * i;
    d.vx_mm_s = 0.125f * float(i);
    d.spin_rad_s = -0.5f * float(i);
    const double rho = d.layer == 0 ? 2000.0 : 4000.0;
    d.mass_kg = rho * std::numbers::pi * std::pow(d.radius_mm * 1e-3, 2) * 0.01;
    s.disks.push_back(d);
  }
  SnapshotDisk root;
  root.kind = DiskKind::Root;
  root.radius_mm = 1.0;
  root.x_mm = 100;
  root.y_mm = 200;
  root.mass_kg = 1074.2 * std::numbers::pi * 1e-6 * 0.01;
  s.disks.push_back(root);
  s.root_chain = {30};
  return s;
}

TEST(LammpsData, DensityGivesTheDiskMassThroughTheSphereVolume) {
  // m = ρ·π·r²·t for the paper's 1 mm grain (DESIGN.md: 8.069e-5 kg).
  const double m = 2568.3 * std::numbers::pi * 1e-6 * 0.01;
  const double rho = sphere_density_for_mass(m, 2e-3);
  EXPECT_NEAR(rho, 2568.3 * 0.01 / (4.0 / 3.0 * 1e-3), 1e-9) << "ρ·π r² t / (4/3 π r³) = 3ρt/(4r)";
  EXPECT_NEAR(sphere_mass_kg(2e-3, rho), m, 1e-12 * m);
  EXPECT_NEAR(m, 8.069e-5, 5e-9);
}

TEST(LammpsData, SnapshotExportKeepsTypesMassesPositionsAndVelocities) {
  const Snapshot s = bed_snapshot();
  const LammpsData d = lammps_data_from_snapshot(s);
  ASSERT_EQ(d.atoms.size(), s.disks.size());
  EXPECT_EQ(d.atom_types, 7) << "3 classes x 2 layers + the root";
  EXPECT_EQ(d.atoms[0].type, 1);
  EXPECT_EQ(d.atoms[16].type, 1 + 3 + 1) << "layer 1, size class 1";
  EXPECT_EQ(d.atoms[30].type, 7);
  EXPECT_DOUBLE_EQ(d.xhi_m, 0.2);
  EXPECT_DOUBLE_EQ(d.zhi_m - d.zlo_m, 0.01);
  for (std::size_t i = 0; i < s.disks.size(); ++i) {
    EXPECT_EQ(d.atoms[i].id, std::int64_t(i) + 1);
    EXPECT_NEAR(sphere_mass_kg(d.atoms[i].diameter_m, d.atoms[i].density_kg_m3), s.disks[i].mass_kg, 1e-12 * s.disks[i].mass_kg);
    EXPECT_EQ(d.atoms[i].x_m, s.disks[i].x_mm / 1000.0);
    EXPECT_EQ(d.velocities[i].wz_rad_s, double(s.disks[i].spin_rad_s));
  }
}

TEST(LammpsData, TextRoundTripIsBitExact) {
  const LammpsData d = lammps_data_from_snapshot(bed_snapshot());
  const LammpsData back = parse_lammps_data(format_lammps_data(d), "round.data");
  EXPECT_EQ(back.atom_types, d.atom_types);
  EXPECT_EQ(back.xhi_m, d.xhi_m);
  EXPECT_EQ(back.zlo_m, d.zlo_m);
  EXPECT_EQ(back.atoms, d.atoms) << "every field of every atom";
  EXPECT_EQ(back.velocities, d.velocities);
}

TEST(LammpsData, ReadsWhatLammpsWriteDataWrites) {
  // The layout of LAMMPS's write_data for atom_style sphere: %-1.16e numbers, image flags,
  // a style comment on Atoms, Velocities in another atom order.
  const std::string text =
      "LAMMPS data file via write_data, version 7 Jan 2022, timestep = 40000\n\n"
      "2 atoms\n3 atom types\n\n"
      "0.0000000000000000e+00 2.0000000000000001e-01 xlo xhi\n"
      "0.0000000000000000e+00 5.6999999999999995e-01 ylo yhi\n"
      "-5.0000000000000001e-04 5.0000000000000001e-04 zlo zhi\n\n"
      "Atoms # sphere\n\n"
      "7 2 1.0000000000000000e-03 1.9262250000000000e+04 1.2345678901234567e-02 3.0000000000000001e-03 0.0000000000000000e+00 0 0 0\n"
      "3 1 2.0000000000000000e-03 9.6311250000000000e+03 4.0000000000000001e-03 1.0000000000000000e-03 0.0000000000000000e+00 0 0 0\n\n"
      "Velocities\n\n"
      "3 1.0e-03 -2.0e-03 0 0 0 5.5\n"
      "7 0 0 0 0 0 -1.25\n";
  const LammpsData d = parse_lammps_data(text, "lammps.data");
  ASSERT_EQ(d.atoms.size(), 2u);
  EXPECT_EQ(d.atoms[0].id, 7);
  EXPECT_EQ(d.atoms[0].x_m, 1.2345678901234567e-02);
  EXPECT_DOUBLE_EQ(d.yhi_m, 0.57);
  ASSERT_EQ(d.velocities.size(), 2u);
  EXPECT_EQ(d.velocities[0].wz_rad_s, -1.25) << "velocities follow the atoms' order, matched by id";
  EXPECT_EQ(d.velocities[1].vx_m_s, 1e-3);
}

void expect_refused(const std::string& text, const std::string& reason) {
  try {
    parse_lammps_data(text, "bad.data");
    ADD_FAILURE() << "accepted: " << reason;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.data"), std::string::npos) << e.what();
  }
}

TEST(LammpsData, BadFilesAreRefusedWithTheLine) {
  const std::string head = "title\n\n1 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n-0.5 0.5 zlo zhi\n\n";
  const std::string atom = "1 1 0.002 1000 0.5 0.5 0\n";
  EXPECT_NO_THROW(parse_lammps_data(head + "Atoms\n\n" + atom, "ok.data"));
  expect_refused(head + "Atoms # atomic\n\n" + atom, "allowed atom_style sphere");
  expect_refused(head + "Atoms\n\n1 1 0.002 1000 0.5 0.5 0.1\n", ":11: z = 0.1");
  expect_refused(head + "Atoms\n\n1 1 0 1000 0.5 0.5 0\n", "diameter");
  expect_refused(head + "Atoms\n\n1 1 0.002 -3 0.5 0.5 0\n", "density");
  expect_refused(head + "Atoms\n\n1 2 0.002 1000 0.5 0.5 0\n", "atom type 2");
  expect_refused(head + "Atoms\n\n1 1 0.002 nan 0.5 0.5 0\n", "not a finite number");
  expect_refused(head + "Atoms\n\n1 1 0.002 1000 0.5\n", "allowed 7 or 10");
  expect_refused(head + "Atoms\n\n" + atom + "2 1 0.002 1000 0.5 0.5 0\n", "header says 1");
  expect_refused(head + "Atoms\n\n" + atom + "\nVelocities\n\n2 0 0 0 0 0 0\n", "atom id 2");
  expect_refused(head + "Atoms\n\n" + atom + "\nVelocities\n\n1 0 0 1 0 0 0\n", "out-of-plane");
  expect_refused(head + "Atoms\n\n" + atom + "\nBonds\n\n1 1 1 1\n", "unknown section 'Bonds'");
  expect_refused("title\n\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n0.1 0.2 0.3 xy xz yz\n", "triclinic");
  expect_refused("title\n\n1 atoms\n1 0 xlo xhi\n0 1 ylo yhi\n", "empty box");
  expect_refused("title\n\n0 1 xlo xhi\n0 1 ylo yhi\n", "no 'N atoms'");
  expect_refused("title\n\n2 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n\nAtoms\n\n1 1 0.002 1000 0.5 0.5 0\n1 1 0.002 1000 0.6 0.5 0\n",
                 "appears twice");
  expect_refused("title\n\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\nfoo\n", "unknown section 'foo'");
}

TEST(LammpsData, Version1SnapshotsHaveNoMassesToExport) {
  Snapshot s = bed_snapshot();
  s.format_version = 1;
  EXPECT_THROW(lammps_data_from_snapshot(s), InputError);
}

}  // namespace
}  // namespace rootdem
