// CSV tables of a snapshot (sim/export_csv.hpp): every value reads back exactly, in the documented
// columns.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sim/export_csv.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {
namespace {

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

TEST(ExportCsv, TablesHoldEveryValueExactly) {
  const auto dir = test::temp_dir("csv");
  Snapshot s;
  s.box_width_mm = 10;
  s.box_height_mm = 10;
  s.growth_spring_force_N = 0.1 + 1e-17;
  for (int i = 0; i < 3; ++i) {
    SnapshotDisk d;
    d.x_mm = 1.0 / 3.0 + i;
    d.y_mm = 2.0 / 7.0;
    d.radius_mm = 0.3;
    d.vx_mm_s = 0.1f;
    d.spin_rad_s = -1.0f / 3.0f;
    d.mass_kg = 7.262e-6;
    d.kind = i == 0 ? DiskKind::Soil : DiskKind::Root;
    s.disks.push_back(d);
  }
  s.root_chain = {1, 2};
  s.root_bonds = {{0, 0}, {0.3f, -0.1f}};
  s.contacts.push_back({0, 1, 1.0f / 3.0f, -0.2f, ContactKind::RootSoil, {0, 0, 0}});
  s.contacts.push_back({0, 0, 0.5f, 0.f, ContactKind::Wall, {0, 0, 0}});
  const auto paths = write_snapshot_csv(s, dir, "t0");
  ASSERT_EQ(paths.size(), 3u);

  const auto disks = read_csv(paths[0]);
  ASSERT_EQ(disks.size(), 4u);
  EXPECT_EQ(disks[0][4], "x_mm");
  EXPECT_EQ(std::stod(disks[1][4]), 1.0 / 3.0);
  EXPECT_EQ(std::stod(disks[2][5]), 2.0 / 7.0);
  EXPECT_EQ(std::stof(disks[1][7]), 0.1f);
  EXPECT_EQ(std::stof(disks[1][9]), -1.0f / 3.0f);
  EXPECT_EQ(disks[2][1], "root");

  const auto contacts = read_csv(paths[1]);
  ASSERT_EQ(contacts.size(), 3u);
  EXPECT_EQ(contacts[1][2], "root_soil");
  EXPECT_EQ(std::stof(contacts[1][3]), 1.0f / 3.0f);
  EXPECT_EQ(contacts[2][2], "wall");
  EXPECT_EQ(std::stod(contacts[2][7]), 0.0) << "left wall contact point at x = 0";
  EXPECT_EQ(std::stod(contacts[2][8]), 2.0 / 7.0);

  const auto root = read_csv(paths[2]);
  ASSERT_EQ(root.size(), 3u);
  ASSERT_EQ(root[1].size(), 8u);
  EXPECT_EQ(root[1][5], "") << "N0 has no bond before it";
  EXPECT_EQ(std::stof(root[2][5]), 0.3f);
  EXPECT_EQ(std::stod(root[2][7]), 0.1 + 1e-17);
  EXPECT_EQ(root[1][7], "");
}

}  // namespace
}  // namespace rootdem
