#include "tests/formats/snapshot_equality.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace rootdem::test {

void expect_same_snapshot(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.t_sim_s, b.t_sim_s);
  EXPECT_EQ(a.t_exp_h, b.t_exp_h);
  EXPECT_EQ(a.box_width_mm, b.box_width_mm);
  EXPECT_EQ(a.box_height_mm, b.box_height_mm);
  EXPECT_EQ(a.surface_y_mm, b.surface_y_mm);
  EXPECT_EQ(a.interface_y_mm, b.interface_y_mm);
  EXPECT_EQ(a.thickness_mm, b.thickness_mm);
  EXPECT_EQ(a.growth_spring_force_N, b.growth_spring_force_N);
  EXPECT_EQ(a.root_chain, b.root_chain);
  ASSERT_EQ(a.disks.size(), b.disks.size());
  // The records have no padding, so byte equality is field equality.
  EXPECT_EQ(std::memcmp(a.disks.data(), b.disks.data(), a.disks.size() * sizeof(SnapshotDisk)), 0);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  EXPECT_EQ(std::memcmp(a.contacts.data(), b.contacts.data(), a.contacts.size() * sizeof(SnapshotContact)), 0);
  ASSERT_EQ(a.root_bonds.size(), b.root_bonds.size());
  EXPECT_EQ(std::memcmp(a.root_bonds.data(), b.root_bonds.data(), a.root_bonds.size() * sizeof(SnapshotBond)), 0);
}

}  // namespace rootdem::test
