// Snapshot files (sim/snapshot_io.hpp): version 2 keeps every field exactly, stored or compressed;
// version-1 files written before the mechanics were added still read; damaged files are refused.
#include <gtest/gtest.h>

#include <fstream>

#include "common/binary_io.hpp"
#include "common/error.hpp"
#include "sim/snapshot_io.hpp"
#include "tests/formats/snapshot_equality.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {
namespace {

Snapshot sample_snapshot() {
  Snapshot s;
  s.t_sim_s = 0.0375;
  s.t_exp_h = 33.9375;
  s.box_width_mm = 40;
  s.box_height_mm = 60;
  s.surface_y_mm = 41.25;
  s.interface_y_mm = 20.5;
  s.thickness_mm = 10;
  s.growth_spring_force_N = 0.3125;
  for (int i = 0; i < 50; ++i) {
    SnapshotDisk d;
    d.x_mm = 1.0 + 0.7 * i + 1e-13 * i;  // digits beyond a float's
    d.y_mm = 2.0 + 0.1 * i;
    d.radius_mm = i % 3 == 0 ? 1.0 : i % 3 == 1 ? 0.5 : 0.3;
    d.kind = i >= 45 ? DiskKind::Root : DiskKind::Soil;
    d.layer = static_cast<std::uint8_t>(i < 20 ? 0 : 1);
    d.size_class = static_cast<std::uint8_t>(i % 3);
    d.vx_mm_s = 0.25f * float(i);
    d.vy_mm_s = -0.5f * float(i);
    d.spin_rad_s = 3.0f - float(i);
    d.mass_kg = 8.0689e-5 / (1 + i);
    s.disks.push_back(d);
  }
  for (std::uint32_t i = 45; i < 50; ++i) s.root_chain.push_back(i);
  for (std::uint32_t i = 0; i + 1 < 45; ++i) {
    SnapshotContact c;
    c.a = i;
    c.b = i + 1;
    c.normal_N = 0.01f * float(i);
    c.shear_N = -0.002f * float(i);
    s.contacts.push_back(c);
  }
  s.contacts.push_back({46, 3, 0.125f, 0.0625f, ContactKind::RootSoil, {0, 0, 0}});
  s.contacts.push_back({0, 2, 0.5f, -0.25f, ContactKind::Wall, {0, 0, 0}});
  s.root_bonds = {{0, 0}, {0.1f, 0.01f}, {0.2f, 0.02f}, {0.3f, 0.03f}, {0.4f, -0.04f}};
  return s;
}

std::vector<char> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

TEST(SnapshotFormat, Version2KeepsEveryFieldStoredOrCompressed) {
  const Snapshot s = sample_snapshot();
  for (SnapshotCodec codec : {SnapshotCodec::Stored, SnapshotCodec::Zlib}) {
    const Snapshot back = decode_snapshot(bytes_of(encode_snapshot(s, codec)), "sample");
    EXPECT_EQ(back.format_version, 2u);
    EXPECT_TRUE(back.has_mechanics());
    test::expect_same_snapshot(s, back);
    EXPECT_DOUBLE_EQ(back.disks[7].x_mm, 1.0 + 0.7 * 7 + 7e-13) << "positions are doubles";
  }
  // The same snapshot always gives the same bytes (no uninitialised padding is written).
  EXPECT_EQ(encode_snapshot(s), encode_snapshot(sample_snapshot()));
}

TEST(SnapshotFormat, FileRoundTripThroughSaveAndLoad) {
  const auto dir = test::temp_dir("snapshot_v2");
  const Snapshot s = sample_snapshot();
  save_snapshot(s, dir / "snapshots" / "a.snap");
  test::expect_same_snapshot(s, load_snapshot(dir / "snapshots" / "a.snap"));
  EXPECT_EQ(list_snapshots(dir).size(), 1u);
}

// tests/render/data/snapshot_v1.snap was written by the version-1 writer (before velocities,
// masses and contacts): a synthetic bed of 60 soil disks and a 5-element root.
TEST(SnapshotFormat, Version1FilesStillRead) {
  const Snapshot s = load_snapshot(std::filesystem::path(ROOTDEM_SOURCE_DIR) / "tests/render/data/snapshot_v1.snap");
  EXPECT_EQ(s.format_version, 1u);
  EXPECT_FALSE(s.has_mechanics());
  EXPECT_DOUBLE_EQ(s.t_sim_s, 0.0125);
  EXPECT_DOUBLE_EQ(s.t_exp_h, 11.3125);
  EXPECT_DOUBLE_EQ(s.box_width_mm, 12);
  EXPECT_DOUBLE_EQ(s.box_height_mm, 16);
  EXPECT_DOUBLE_EQ(s.surface_y_mm, 10.6);
  ASSERT_TRUE(s.interface_y_mm.has_value());
  EXPECT_DOUBLE_EQ(*s.interface_y_mm, 4);
  ASSERT_EQ(s.disks.size(), 65u);
  EXPECT_EQ(s.root_chain, (std::vector<std::uint32_t>{60, 61, 62, 63, 64}));
  EXPECT_FLOAT_EQ(static_cast<float>(s.disks[0].x_mm), 1.03066492f);
  EXPECT_FLOAT_EQ(static_cast<float>(s.disks[0].y_mm), 1.00532496f);
  EXPECT_FLOAT_EQ(static_cast<float>(s.disks[0].radius_mm), 0.996352434f);
  EXPECT_EQ(s.disks[0].layer, 1);
  EXPECT_EQ(s.disks[60].kind, DiskKind::Root);
  EXPECT_FLOAT_EQ(static_cast<float>(s.disks[64].x_mm), 7.05406952f);
  EXPECT_EQ(s.disks[5].mass_kg, 0.0);
  EXPECT_TRUE(s.contacts.empty());
  EXPECT_TRUE(s.root_bonds.empty());
}

TEST(SnapshotFormat, DamagedFilesAreRefused) {
  const std::string good = encode_snapshot(sample_snapshot());
  // Any flipped payload byte breaks the checksum.
  std::string flipped = good;
  flipped[40] ^= 0x10;
  EXPECT_THROW(decode_snapshot(bytes_of(flipped), "flipped"), InputError);
  // Truncated.
  EXPECT_THROW(decode_snapshot(bytes_of(good.substr(0, good.size() - 9)), "short"), InputError);
  // A future version.
  std::string future = good;
  future[8] = 3;
  EXPECT_THROW(decode_snapshot(bytes_of(future), "future"), InputError);
  EXPECT_THROW(decode_snapshot({}, "empty"), InputError);
}

// Builds a valid container around a hand-made v2 payload, so the checks past the checksum are hit.
std::vector<char> container(const BinaryWriter& payload) { return bytes_of(payload.container("RDSNAP", 2)); }

BinaryWriter body_of(const Snapshot& s) {
  BinaryWriter body;
  body.put(s.t_sim_s);
  body.put(s.t_exp_h);
  body.put(s.box_width_mm);
  body.put(s.box_height_mm);
  body.put(s.surface_y_mm);
  body.put<std::uint8_t>(0);
  body.put(0.0);
  body.put(s.thickness_mm);
  body.put(s.growth_spring_force_N);
  body.put_vector(s.disks);
  body.put_vector(s.root_chain);
  body.put_vector(s.contacts);
  body.put_vector(s.root_bonds);
  return body;
}

BinaryWriter stored(const BinaryWriter& body, std::uint8_t codec = 0, std::uint64_t claimed = 0) {
  BinaryWriter p;
  p.put(codec);
  p.put<std::uint64_t>(claimed ? claimed : body.bytes().size());
  p.put_vector(body.bytes());
  return p;
}

TEST(SnapshotFormat, InconsistentContentIsRefusedWithTheReason) {
  const Snapshot good = sample_snapshot();
  EXPECT_NO_THROW(decode_snapshot(container(stored(body_of(good))), "good"));
  auto refused = [&](Snapshot s, const std::string& reason) {
    try {
      decode_snapshot(container(stored(body_of(s))), "bad.snap");
      ADD_FAILURE() << "accepted: " << reason;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.snap"), std::string::npos) << e.what();
    }
  };
  Snapshot s = good;
  s.contacts[3].b = 50;
  refused(s, "contact element index out of range");
  s = good;
  s.contacts.back().b = 4;  // wall 4 does not exist
  refused(s, "contact element index out of range");
  s = good;
  s.contacts[0].kind = static_cast<ContactKind>(7);
  refused(s, "contact kind out of range");
  s = good;
  s.contacts[0].normal_N = std::numeric_limits<float>::quiet_NaN();
  refused(s, "non-finite force");
  s = good;
  s.disks[2].vx_mm_s = std::numeric_limits<float>::infinity();
  refused(s, "non-finite velocity");
  s = good;
  s.disks[2].radius_mm = 0;
  refused(s, "non-positive radius");
  s = good;
  s.root_chain.push_back(99);
  refused(s, "root chain index out of range");
  s = good;
  s.root_bonds.pop_back();
  refused(s, "root bond count");
  s = good;
  s.disks[1].kind = static_cast<DiskKind>(9);
  refused(s, "disk kind out of range");
}

TEST(SnapshotFormat, CodecAndSizeClaimsAreChecked) {
  const BinaryWriter body = body_of(sample_snapshot());
  EXPECT_THROW(decode_snapshot(container(stored(body, 2)), "codec"), InputError);
  EXPECT_THROW(decode_snapshot(container(stored(body, 0, body.bytes().size() + 1)), "size"), InputError);
  // A zlib body that claims to inflate beyond deflate's 1032:1 limit is refused before allocation.
  BinaryWriter bomb;
  bomb.put<std::uint8_t>(1);
  bomb.put<std::uint64_t>(1ull << 40);
  bomb.put_vector(std::vector<char>(16, 'x'));
  try {
    decode_snapshot(container(bomb), "bomb");
    ADD_FAILURE() << "accepted a 1 TiB claim";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("claims"), std::string::npos) << e.what();
  }
  // Garbage instead of a zlib stream.
  EXPECT_THROW(decode_snapshot(container(stored(body, 1)), "not zlib"), InputError);
}

}  // namespace
}  // namespace rootdem
