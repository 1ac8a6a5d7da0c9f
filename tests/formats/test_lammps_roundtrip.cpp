// A rootdem bed through LAMMPS itself: export → `lmp` read_data → write_data → rootdem's reader.
// Positions must come back equal to the last bit and masses (density · 4/3·π·r³ in LAMMPS) to
// 1e-6. Skipped, with the reason, when `lmp` (Debian's lammps package) is not installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>

#include "sim/export_lammps.hpp"
#include "sim/lammps_data.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {
namespace {

bool have_lmp() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

Snapshot small_bed() {
  Snapshot s;
  s.box_width_mm = 40;
  s.box_height_mm = 60;
  s.thickness_mm = 10;
  const double radii[3] = {1.0, 0.5, 0.3};
  std::uint32_t seed = 12345;
  auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) / double(1u << 24);
  };
  for (int i = 0; i < 120; ++i) {
    SnapshotDisk d;
    d.size_class = static_cast<std::uint8_t>(i % 3);
    d.radius_mm = radii[d.size_class];
    // Irrational-looking coordinates that use all 53 bits.
    d.x_mm = 1.5 + 37.0 * next();
    d.y_mm = 1.5 + 50.0 * next();
    d.vx_mm_s = static_cast<float>(next() - 0.5);
    d.vy_mm_s = static_cast<float>(next() - 0.5);
    d.spin_rad_s = static_cast<float>(20 * next() - 10);
    d.mass_kg = 2568.3 * std::numbers::pi * std::pow(d.radius_mm * 1e-3, 2) * 0.01;
    s.disks.push_back(d);
  }
  return s;
}

TEST(LammpsRoundTrip, ReadDataWriteDataKeepsPositionsAndMasses) {
  if (!have_lmp()) GTEST_SKIP() << "lmp not installed (Debian package lammps): LAMMPS round trip not run";
  const auto dir = test::temp_dir("lammps_roundtrip");
  const Snapshot s = small_bed();
  write_lammps_data(lammps_data_from_snapshot(s), dir / "bed.data");
  {
    std::ofstream in(dir / "in.roundtrip");
    in << "units si\ndimension 2\natom_style sphere\natom_modify map array\nboundary f f p\n"
          "read_data bed.data\nwrite_data back.data\n"
          // The masses read_data set (LAMMPS's own 4/3·π·r³ · density), for atoms of each size.
          "variable m1 equal mass[1]\nvariable m2 equal mass[2]\nvariable m3 equal mass[3]\n"
          "print \"${m1} ${m2} ${m3}\" file masses.txt screen no\n";
  }
  const std::string cmd = "cd '" + dir.string() + "' && lmp -in in.roundtrip -log none -screen none > lmp.out 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "lmp failed; see " << (dir / "lmp.out");
  const LammpsData back = read_lammps_data(dir / "back.data");
  ASSERT_EQ(back.atoms.size(), s.disks.size());
  ASSERT_EQ(back.velocities.size(), s.disks.size());
  double worst_mass = 0, worst_position = 0;
  for (std::size_t k = 0; k < back.atoms.size(); ++k) {
    const LammpsAtom& a = back.atoms[k];
    ASSERT_GE(a.id, 1);
    ASSERT_LE(a.id, std::int64_t(s.disks.size()));
    const SnapshotDisk& d = s.disks[std::size_t(a.id - 1)];
    EXPECT_EQ(a.x_m, d.x_mm / 1000.0) << "atom " << a.id;
    EXPECT_EQ(a.y_m, d.y_mm / 1000.0) << "atom " << a.id;
    EXPECT_EQ(a.diameter_m, 2 * (d.radius_mm / 1000.0));
    worst_position = std::max({worst_position, std::fabs(a.x_m * 1000.0 - d.x_mm), std::fabs(a.y_m * 1000.0 - d.y_mm)});
    const double m = sphere_mass_kg(a.diameter_m, a.density_kg_m3);
    worst_mass = std::max(worst_mass, std::fabs(m - d.mass_kg) / d.mass_kg);
    EXPECT_EQ(back.velocities[k].wz_rad_s, double(d.spin_rad_s));
  }
  EXPECT_LT(worst_mass, 1e-6);
  std::ifstream masses(dir / "masses.txt");
  for (std::size_t i = 0; i < 3; ++i) {
    double m = 0;
    ASSERT_TRUE(masses >> m) << "masses.txt from lmp";
    EXPECT_NEAR(m, s.disks[i].mass_kg, 1e-6 * s.disks[i].mass_kg) << "LAMMPS's mass of atom " << i + 1;
  }
  RecordProperty("worst_relative_mass_error", std::to_string(worst_mass));
  std::printf("LAMMPS round trip: %zu atoms, worst relative mass error %.3g, worst position error %.3g mm\n",
              back.atoms.size(), worst_mass, worst_position);
}

// The same check must fail for a density written the naive way (the areal density ρ·t, as
// `set density/disc` would take it): LAMMPS then gives each disk a mass off by 4r/(3t).
TEST(LammpsRoundTrip, NaiveDensityFailsTheMassCheck) {
  const Snapshot s = small_bed();
  LammpsData d = lammps_data_from_snapshot(s);
  double worst = 0;
  for (std::size_t k = 0; k < d.atoms.size(); ++k) {
    d.atoms[k].density_kg_m3 = 2568.3;  // ρ, not m / (4/3 π r³)
    const double m = sphere_mass_kg(d.atoms[k].diameter_m, d.atoms[k].density_kg_m3);
    worst = std::max(worst, std::fabs(m - s.disks[k].mass_kg) / s.disks[k].mass_kg);
  }
  EXPECT_GT(worst, 1e-6);
}

}  // namespace
}  // namespace rootdem
