// Snapshots saved for re-rendering come back exactly and render the same.
#include <gtest/gtest.h>

#include <fstream>

#include "common/error.hpp"
#include "render/frame_renderer.hpp"
#include "render/synthetic_bed.hpp"
#include "tests/support/render_builders.hpp"
#include "sim/snapshot_io.hpp"

namespace rootdem::render {
namespace {

using testing::TempDir;

TEST(SnapshotRoundTrip, SaveLoadKeepsEveryField) {
  TempDir tmp("snap");
  SyntheticBedDef def;
  def.soil_disks = 500;
  def.box_width_mm = 30;
  def.box_height_mm = 40;
  def.root_elements = 12;
  def.interface_y_mm = 10;
  Snapshot s = synthetic_bed(def);
  s.t_sim_s = 0.0125;
  s.t_exp_h = 11.3;
  const auto path = tmp.path() / "snapshots" / "a.snap";
  save_snapshot(s, path);
  const Snapshot back = load_snapshot(path);
  EXPECT_EQ(back.t_sim_s, s.t_sim_s);
  EXPECT_EQ(back.t_exp_h, s.t_exp_h);
  EXPECT_EQ(back.box_width_mm, s.box_width_mm);
  EXPECT_EQ(back.box_height_mm, s.box_height_mm);
  EXPECT_EQ(back.surface_y_mm, s.surface_y_mm);
  EXPECT_EQ(back.interface_y_mm, s.interface_y_mm);
  EXPECT_EQ(back.root_chain, s.root_chain);
  ASSERT_EQ(back.disks.size(), s.disks.size());
  for (std::size_t i = 0; i < s.disks.size(); ++i) {
    EXPECT_EQ(back.disks[i].x_mm, s.disks[i].x_mm);
    EXPECT_EQ(back.disks[i].y_mm, s.disks[i].y_mm);
    EXPECT_EQ(back.disks[i].radius_mm, s.disks[i].radius_mm);
    EXPECT_EQ(back.disks[i].kind, s.disks[i].kind);
    EXPECT_EQ(back.disks[i].layer, s.disks[i].layer);
    EXPECT_EQ(back.disks[i].size_class, s.disks[i].size_class);
  }
  RenderOptions o;
  o.scale_px_per_mm = 4;
  FrameRenderer r(o);
  EXPECT_EQ(cv::norm(r.photo(s), r.photo(back), cv::NORM_INF), 0);
  EXPECT_EQ(list_snapshots(tmp.path()), std::vector<std::filesystem::path>{path});
}

TEST(SnapshotRoundTrip, CorruptFileIsRefused) {
  TempDir tmp("snap_bad");
  Snapshot s = testing::empty_box(10, 10, 5);
  const auto path = tmp.path() / "b.snap";
  save_snapshot(s, path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(30);
    f.put('\x7f');
  }
  EXPECT_THROW(load_snapshot(path), InputError);
}

}  // namespace
}  // namespace rootdem::render
