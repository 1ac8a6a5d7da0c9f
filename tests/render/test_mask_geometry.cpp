// The root mask is exact (area, centre, orientation) and the photo view shares its geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "render/frame_renderer.hpp"
#include "render/photo_palette.hpp"
#include "render/synthetic_bed.hpp"
#include "tests/support/render_builders.hpp"

namespace rootdem::render {
namespace {

using testing::add_disk;
using testing::at_scale;
using testing::centroid_px;
using testing::empty_box;

// Disks on a jittered grid, none overlapping, radii cycling through the paper's sizes and a big one.
Snapshot scattered_roots(double box_mm, std::size_t n) {
  Snapshot s = empty_box(box_mm, box_mm, box_mm);
  const double radii[] = {0.3, 0.5, 1.0, 2.5};
  const std::size_t per_row = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double pitch = box_mm / static_cast<double>(per_row);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = radii[i % 4];
    const double jx = std::fmod(static_cast<double>(i) * 0.618034, 1.0) - 0.5;
    const double jy = std::fmod(static_cast<double>(i) * 0.414214, 1.0) - 0.5;
    const double x = (static_cast<double>(i % per_row) + 0.5) * pitch + jx * (pitch - 2 * r - 0.1);
    const double y = (static_cast<double>(i / per_row) + 0.5) * pitch + jy * (pitch - 2 * r - 0.1);
    add_disk(s, x, y, r, DiskKind::Root);
  }
  return s;
}

TEST(MaskGeometry, AreaMatchesSumOfDiskAreasWithinOnePercent) {
  for (double scale : {10.0, 7.3, 3.0}) {
    FrameRenderer renderer(at_scale(scale));
    const Snapshot snap = scattered_roots(100, 400);
    double expected_px = 0;
    for (const auto& d : snap.disks) expected_px += std::numbers::pi * std::pow(d.radius_mm * scale, 2);
    const cv::Mat mask = renderer.mask(snap);
    ASSERT_EQ(mask.type(), CV_8UC1);
    const double counted = cv::countNonZero(mask);
    EXPECT_NEAR(counted / expected_px, 1.0, 0.01) << "at " << scale << " px/mm";
    // Binary, no antialiasing.
    EXPECT_EQ(cv::countNonZero(mask == 255) + cv::countNonZero(mask == 0), mask.rows * mask.cols);
  }
}

TEST(MaskGeometry, OneBigDiskHasItsAreaAndCentre) {
  FrameRenderer renderer(at_scale(10));
  Snapshot snap = empty_box(60, 50, 40);
  add_disk(snap, 31.23, 17.89, 12.0, DiskKind::Root);
  const cv::Mat mask = renderer.mask(snap);
  EXPECT_NEAR(cv::countNonZero(mask) / (std::numbers::pi * 120.0 * 120.0), 1.0, 0.001);
  const cv::Point2d c = centroid_px(mask);
  EXPECT_NEAR(c.x, 312.3, 0.05);
  EXPECT_NEAR(c.y, (50 - 17.89) * 10, 0.05);
}

TEST(MaskGeometry, DiskCentreLandsOnTheRightPixel) {
  RenderOptions o = at_scale(10);
  o.margin_mm = 2;
  FrameRenderer renderer(o);
  Snapshot snap = empty_box(40, 30, 25);
  add_disk(snap, 12.34, 5.67, 1.0, DiskKind::Root);  // low in the box: near the image bottom
  add_disk(snap, 3.0, 27.0, 0.5, DiskKind::Root);    // top left
  const cv::Mat mask = renderer.mask(snap);
  ASSERT_EQ(mask.cols, 440);
  ASSERT_EQ(mask.rows, 340);
  // (x + margin) * s, (height + margin - y) * s
  EXPECT_EQ(mask.at<std::uint8_t>(static_cast<int>((30 + 2 - 5.67) * 10), static_cast<int>((12.34 + 2) * 10)), 255);
  EXPECT_EQ(mask.at<std::uint8_t>((30 + 2 - 27) * 10, (3 + 2) * 10), 255);
  // Nothing where a flipped or mirrored image would put them.
  EXPECT_EQ(mask.at<std::uint8_t>(static_cast<int>((2 + 5.67) * 10), static_cast<int>((12.34 + 2) * 10)), 0);
  EXPECT_EQ(mask.at<std::uint8_t>((30 + 2 - 27) * 10, 440 - (3 + 2) * 10), 0);

  cv::Mat lower = mask.clone();
  lower(cv::Rect(0, 0, mask.cols, 150)).setTo(0);
  const cv::Point2d c = centroid_px(lower);
  EXPECT_NEAR(c.x, (12.34 + 2) * 10, 0.1);
  EXPECT_NEAR(c.y, (30 + 2 - 5.67) * 10, 0.1);
}

TEST(MaskGeometry, SoilIsNotInTheMask) {
  FrameRenderer renderer(at_scale(5));
  Snapshot snap = empty_box(20, 20, 15);
  add_disk(snap, 5, 5, 2, DiskKind::Soil);
  add_disk(snap, 15, 5, 2, DiskKind::Root);
  const cv::Mat mask = renderer.mask(snap);
  EXPECT_EQ(mask.at<std::uint8_t>(75, 25), 0);
  EXPECT_EQ(mask.at<std::uint8_t>(75, 75), 255);
}

// Photo pixels segmented the simplest way (lighter than half-way between root and background).
cv::Mat bright_pixels(const cv::Mat& photo_bgr, double threshold) {
  cv::Mat grey, out;
  cv::cvtColor(photo_bgr, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, out, threshold, 255, cv::THRESH_BINARY);
  return out;
}

double luma(const Rgb& c) { return 255.0 * (0.299 * c.r + 0.587 * c.g + 0.114 * c.b); }

TEST(MaskGeometry, PhotoAndMaskAgreeOnTheRootAlone) {
  FrameRenderer renderer(at_scale(8));
  Snapshot snap = empty_box(50, 60, 55);
  for (int k = 0; k < 40; ++k) add_disk(snap, 25 + 6 * std::sin(k / 7.0), 52 - 1.0 * k, 1.0, DiskKind::Root);
  const cv::Mat photo = renderer.photo(snap);
  const cv::Mat mask = renderer.mask(snap);
  ASSERT_EQ(photo.size(), mask.size());
  const cv::Mat seg = bright_pixels(photo, (luma(kRootColour) + luma(kPoreColour)) / 2);
  cv::Mat differ;
  cv::bitwise_xor(seg, mask, differ);
  EXPECT_LT(cv::countNonZero(differ), 0.01 * cv::countNonZero(mask));
  const auto a = centroid_px(seg), b = centroid_px(mask);
  EXPECT_NEAR(a.x, b.x, 0.05);
  EXPECT_NEAR(a.y, b.y, 0.05);
  EXPECT_EQ(cv::boundingRect(seg), cv::boundingRect(mask));
}

TEST(MaskGeometry, PhotoAndMaskAgreeInSoil) {
  const Snapshot snap =
      synthetic_bed({.soil_disks = 3000, .box_width_mm = 60, .box_height_mm = 100, .root_elements = 30});
  FrameRenderer renderer(at_scale(10));
  const cv::Mat photo = renderer.photo(snap);
  const cv::Mat mask = renderer.mask(snap);
  // Halfway between the root and the brightest grain tone.
  const cv::Mat seg = bright_pixels(photo, 180);
  cv::Mat both, either;
  cv::bitwise_and(seg, mask, both);
  cv::bitwise_or(seg, mask, either);
  EXPECT_GT(static_cast<double>(cv::countNonZero(both)) / cv::countNonZero(either), 0.97);
  const auto a = centroid_px(seg), b = centroid_px(mask);
  EXPECT_NEAR(a.x, b.x, 0.2);
  EXPECT_NEAR(a.y, b.y, 0.2);
}

}  // namespace
}  // namespace rootdem::render

namespace rootdem::render {
namespace {

// Point sprites and quads cover the same pixel centres and run the same fragment shader, so the
// fast path must not change a single byte, including for disks cut by the image edge.
TEST(MaskGeometry, PointSpritesAndQuadsDrawTheSameBytes) {
  Snapshot snap = synthetic_bed({.soil_disks = 1200, .box_width_mm = 40, .box_height_mm = 60, .root_elements = 40});
  for (double y : {5.0, 20.0, 35.0}) {
    add_disk(snap, -0.4, y, 1.0, DiskKind::Root);  // centre outside the image, rim inside
    add_disk(snap, 40.6, y, 0.7, DiskKind::Root);
  }
  add_disk(snap, 20, 60.5, 1.0, DiskKind::Root);
  for (double scale : {10.0, 7.3}) {
    RenderOptions points = at_scale(scale), quads = at_scale(scale);
    quads.force_quads = true;
    FrameRenderer a(points), b(quads);
    EXPECT_EQ(cv::norm(a.photo(snap), b.photo(snap), cv::NORM_INF), 0) << scale;
    const cv::Mat ma = a.mask(snap), mb = b.mask(snap);
    EXPECT_EQ(cv::norm(ma, mb, cv::NORM_INF), 0) << scale;
    EXPECT_EQ(ma.at<std::uint8_t>(static_cast<int>((60 - 20) * scale), 0), 255);
    EXPECT_EQ(ma.at<std::uint8_t>(static_cast<int>((60 - 20) * scale), ma.cols - 1), 255);
  }
}

// A disk wider than the largest point sprite falls back to a quad and keeps its exact area.
TEST(MaskGeometry, DiskBeyondThePointSizeLimitIsStillExact) {
  FrameRenderer renderer(at_scale(10));
  ASSERT_LT(renderer.max_point_sprite_radius_px(), 300);
  ASSERT_GT(renderer.max_point_sprite_radius_px(), 50);  // the paper's grains stay sprites up to 50 px/mm
  Snapshot snap = empty_box(100, 100, 90);
  add_disk(snap, 50.05, 49.95, 30.0, DiskKind::Root);  // 601 px across
  add_disk(snap, 5, 5, 1.0, DiskKind::Root);
  const cv::Mat mask = renderer.mask(snap);
  const double expected = std::numbers::pi * (300.0 * 300.0 + 10.0 * 10.0);
  EXPECT_NEAR(cv::countNonZero(mask) / expected, 1.0, 0.001);
  EXPECT_EQ(mask.at<std::uint8_t>(500, 500), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(950, 50), 255);
}

}  // namespace
}  // namespace rootdem::render
