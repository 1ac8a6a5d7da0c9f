// The renderer as a whole: reproducible bytes, empty snapshots, bad input, annotations, context errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "render/frame_renderer.hpp"
#include "render/gl_context.hpp"
#include "render/photo_palette.hpp"
#include "render/synthetic_bed.hpp"
#include "tests/support/render_builders.hpp"

namespace rootdem::render {
namespace {

using testing::add_disk;
using testing::at_scale;
using testing::empty_box;

cv::Vec3b bgr_of(const Rgb& c) {
  return {static_cast<std::uint8_t>(std::lround(c.b * 255)), static_cast<std::uint8_t>(std::lround(c.g * 255)),
          static_cast<std::uint8_t>(std::lround(c.r * 255))};
}

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

Snapshot small_bed() {
  return synthetic_bed(
      {.soil_disks = 1000, .box_width_mm = 50, .box_height_mm = 50, .root_elements = 25, .interface_y_mm = 20});
}

TEST(FrameRenderer, SameSnapshotRendersByteIdentically) {
  const Snapshot snap = small_bed();
  FrameRenderer a(at_scale(10));
  const cv::Mat photo1 = a.photo(snap), mask1 = a.mask(snap);
  const cv::Mat photo2 = a.photo(snap), mask2 = a.mask(snap);
  EXPECT_TRUE(same_bytes(photo1, photo2));
  EXPECT_TRUE(same_bytes(mask1, mask2));
  FrameRenderer b(at_scale(10));  // a second context draws the same bytes too
  EXPECT_TRUE(same_bytes(photo1, b.photo(snap)));
  EXPECT_TRUE(same_bytes(mask1, b.mask(snap)));
}

TEST(FrameRenderer, ReusedOutputImagesAreOverwrittenCompletely) {
  const Snapshot snap = small_bed();
  FrameRenderer r(at_scale(6));
  cv::Mat photo(10, 10, CV_8UC3, cv::Scalar(1, 2, 3)), mask;
  r.photo(snap, photo);
  r.mask(snap, mask);
  EXPECT_TRUE(same_bytes(photo, r.photo(snap)));
  EXPECT_TRUE(same_bytes(mask, r.mask(snap)));
  const std::uint8_t* before = photo.data;
  r.photo(snap, photo);
  EXPECT_EQ(photo.data, before);  // memory reused, not reallocated
}

TEST(FrameRenderer, EmptySnapshotRenders) {
  FrameRenderer r(at_scale(10));
  const Snapshot snap = empty_box(20, 30, 25);
  const cv::Mat photo = r.photo(snap);
  const cv::Mat mask = r.mask(snap);
  ASSERT_EQ(photo.size(), cv::Size(200, 300));
  ASSERT_EQ(photo.type(), CV_8UC3);
  ASSERT_EQ(mask.size(), cv::Size(200, 300));
  EXPECT_EQ(cv::countNonZero(mask), 0);
  EXPECT_EQ(photo.at<cv::Vec3b>(10, 100), bgr_of(kAirColour));    // above the surface (row 50)
  EXPECT_EQ(photo.at<cv::Vec3b>(200, 100), bgr_of(kPoreColour));  // below it
}

TEST(FrameRenderer, PhotoShowsRootLightAndSoilByLayer) {
  const Snapshot snap = small_bed();
  FrameRenderer r(at_scale(10));
  const cv::Mat photo = r.photo(snap);
  cv::Mat grey;
  cv::cvtColor(photo, grey, cv::COLOR_BGR2GRAY);
  const cv::Mat mask = r.mask(snap);
  cv::Mat root_core, soil_region;
  cv::erode(mask, root_core, cv::Mat(), cv::Point(-1, -1), 2);
  EXPECT_GT(cv::mean(grey, root_core)[0], 220);
  // Grain centres by layer: the top layer is lighter than the bottom one.
  double sum[2] = {}, n[2] = {};
  const auto g = r.geometry(snap);
  for (const auto& d : snap.disks) {
    if (d.kind != DiskKind::Soil) continue;
    const int col = static_cast<int>(g.x_px(d.x_mm)), row = static_cast<int>(g.y_px(d.y_mm));
    if (mask.at<std::uint8_t>(row, col)) continue;
    sum[d.layer] += grey.at<std::uint8_t>(row, col);
    n[d.layer] += 1;
  }
  ASSERT_GT(n[0], 100);
  ASSERT_GT(n[1], 100);
  EXPECT_GT(sum[0] / n[0], sum[1] / n[1] + 5);
  EXPECT_LT(sum[0] / n[0], 170);
}

TEST(FrameRenderer, FrameAndScaleBarOnlyWhenAskedAndNeverOnTheMask) {
  const Snapshot snap = small_bed();
  RenderOptions plain = at_scale(10);
  RenderOptions annotated = plain;
  annotated.frame = true;
  annotated.scale_bar = true;
  FrameRenderer a(plain), b(annotated);
  const cv::Mat p0 = a.photo(snap), p1 = b.photo(snap);
  EXPECT_TRUE(same_bytes(a.mask(snap), b.mask(snap)));
  EXPECT_EQ(p1.at<cv::Vec3b>(250, 1), bgr_of(kFrameColour));
  EXPECT_NE(p0.at<cv::Vec3b>(250, 1), bgr_of(kFrameColour));
  // A 10 mm bar (a fifth of 50 mm) in the top left, in the air.
  cv::Mat bar_region = p1(cv::Rect(0, 0, 250, 40)), grey;
  cv::cvtColor(bar_region, grey, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(grey > 240), 100 * 4);
  cv::cvtColor(p0(cv::Rect(0, 0, 250, 40)), grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(grey > 240), 0);
}

TEST(FrameRenderer, BadScaleIsAnInputError) {
  for (double s : {0.0, -3.0, 1000.0}) {
    try {
      FrameRenderer r(at_scale(s));
      FAIL() << "scale " << s << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("allowed 0.5-50 px/mm"), std::string::npos) << e.what();
    }
  }
  FrameRenderer r(at_scale(50));
  EXPECT_THROW(r.photo(empty_box(200, 250, 240)), InputError);  // 10000 x 12500 px
  EXPECT_THROW(r.mask(empty_box(0, 0, 0)), InputError);
}

TEST(FrameRenderer, BadDiskIsAnInputError) {
  FrameRenderer r(at_scale(4));
  Snapshot snap = empty_box(20, 20, 10);
  add_disk(snap, 5, 5, 1, DiskKind::Soil);
  add_disk(snap, std::nan(""), 5, 1, DiskKind::Root);
  EXPECT_THROW(r.photo(snap), InputError);
  snap.disks[1].x_mm = 5;
  snap.disks[1].radius_mm = 0;
  EXPECT_THROW(r.mask(snap), InputError);
}

TEST(FrameRenderer, DisksOutsideTheBoxAreClippedNotFatal) {
  FrameRenderer r(at_scale(4));
  Snapshot snap = empty_box(20, 20, 10);
  add_disk(snap, -0.5, 10, 1, DiskKind::Root);   // half beyond the left wall
  add_disk(snap, 10, 1e6, 1, DiskKind::Root);    // far away
  const cv::Mat mask = r.mask(snap);
  EXPECT_GT(cv::countNonZero(mask), 0);
  EXPECT_EQ(mask.at<std::uint8_t>(40, 0), 255);
}

TEST(FrameRenderer, ImpossibleContextIsAClearError) {
  ContextOptions o;
  o.gl_major = 9;
  o.gl_minor = 9;
  try {
    create_offscreen_context(o);
    FAIL() << "a GL 9.9 context was made";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create an OSMesa OpenGL 9.9 core context"), std::string::npos)
        << e.what();
  }
}

TEST(FrameRenderer, MakingAContextLeavesTheProcessEnvironmentAlone) {
  const char* before = std::getenv("LP_NUM_THREADS");
  const std::string had = before ? before : "(unset)";
  FrameRenderer r(at_scale(2));
  const char* after = std::getenv("LP_NUM_THREADS");
  EXPECT_EQ(after ? std::string(after) : std::string("(unset)"), had);
  EXPECT_NE(r.gl_description().find("llvmpipe"), std::string::npos) << r.gl_description();
}

}  // namespace
}  // namespace rootdem::render
