// Snapshots saved for re-rendering come back exactly and render the same.
#include <gtest/gtest.h>

#include <fstream>

#include "common/error.hpp"
#include "render/frame_renderer.hpp"
#include "render/synthetic_bed.hpp"
#include "tests/support/render_builders.hpp"
#include "sim/snapshot_io.hpp"
#include "tests/formats/snapshot_equality.hpp"

namespace rootdem::render {
namespace {

using testing::TempDir;

TEST(SnapshotRoundTrip, SaveLoadKeepsEveryField) {
  TempDir tmp("snap");
  Snapshot s = synthetic_bed(
      {.soil_disks = 500, .box_width_mm = 30, .box_height_mm = 40, .root_elements = 12, .interface_y_mm = 10});
  s.t_sim_s = 0.0125;
  s.t_exp_h = 11.3;
  const auto path = tmp.path() / "snapshots" / "a.snap";
  save_snapshot(s, path);
  const Snapshot back = load_snapshot(path);
  test::expect_same_snapshot(s, back);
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
