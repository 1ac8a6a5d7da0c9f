#include "tests/formats/snapshot_equality.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace rootdem::test {
namespace {

// Byte equality of two equally long record arrays; an empty vector's data() may be null, which
// memcmp must not be given even for zero bytes.
template <class Record>
bool same_bytes(const std::vector<Record>& a, const std::vector<Record>& b) {
  return a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Record)) == 0;
}

}  // namespace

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
  EXPECT_TRUE(same_bytes(a.disks, b.disks));
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  EXPECT_TRUE(same_bytes(a.contacts, b.contacts));
  ASSERT_EQ(a.root_bonds.size(), b.root_bonds.size());
  EXPECT_TRUE(same_bytes(a.root_bonds, b.root_bonds));
}

}  // namespace rootdem::test
