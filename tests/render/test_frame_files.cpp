// Frame files: names on both clocks, PNG contents equal to the rendered images, nothing half-written.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "common/error.hpp"
#include "render/frame_files.hpp"
#include "render/synthetic_bed.hpp"
#include "tests/support/render_builders.hpp"

namespace rootdem::render {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
using testing::at_scale;

Snapshot bed_at(double t_sim_s, double t_exp_h) {
  Snapshot s = synthetic_bed({.soil_disks = 600, .box_width_mm = 40, .box_height_mm = 40, .root_elements = 15});
  s.t_sim_s = t_sim_s;
  s.t_exp_h = t_exp_h;
  return s;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FrameFiles, StemNamesBothClocks) {
  EXPECT_EQ(frame_stem(bed_at(0.05, 45.3)), "t0.0500s_45.3h");
  EXPECT_EQ(frame_stem(bed_at(0.2, 181.0)), "t0.2000s_181.0h");
  EXPECT_EQ(frame_stem(bed_at(0, 0)), "t0.0000s_0.0h");
  EXPECT_THROW(frame_stem(bed_at(-0.1, 0)), InputError);
  EXPECT_THROW(frame_stem(bed_at(std::nan(""), 0)), InputError);
}

TEST(FrameFiles, ViewsParse) {
  EXPECT_EQ(parse_frame_views("photo"), FrameViews::Photo);
  EXPECT_EQ(parse_frame_views("mask"), FrameViews::Mask);
  EXPECT_EQ(parse_frame_views("both"), FrameViews::Both);
  EXPECT_EQ(parse_frame_views("forces"), FrameViews::Forces);
  try {
    parse_frame_views("x-ray");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("allowed photo, mask, both or forces"), std::string::npos);
  }
}

TEST(FrameFiles, WritesBothViewsAsTheyWereRendered) {
  TempDir tmp("frames");
  FrameRenderer renderer(at_scale(5));
  const Snapshot snap = bed_at(0.05, 45.3);
  FrameWriter writer(renderer, tmp.path() / "frames");
  const FrameFiles f = writer.write(snap);
  ASSERT_TRUE(f.photo_png && f.mask_png);
  EXPECT_EQ(f.photo_png->filename(), "t0.0500s_45.3h_photo.png");
  EXPECT_EQ(f.mask_png->filename(), "t0.0500s_45.3h_mask.png");
  EXPECT_GT(f.render_ms, 0);
  EXPECT_GT(f.encode_ms, 0);
  EXPECT_EQ(names_in(tmp.path() / "frames"),
            (std::vector<std::string>{"t0.0500s_45.3h_mask.png", "t0.0500s_45.3h_photo.png"}));

  const cv::Mat photo = cv::imread(f.photo_png->string(), cv::IMREAD_UNCHANGED);
  const cv::Mat mask = cv::imread(f.mask_png->string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(photo.type(), CV_8UC3);
  ASSERT_EQ(mask.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(photo, renderer.photo(snap), cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(mask, renderer.mask(snap), cv::NORM_INF), 0);
  EXPECT_GT(cv::countNonZero(mask == 255), 0);
  EXPECT_EQ(cv::countNonZero(mask == 255) + cv::countNonZero(mask == 0), mask.rows * mask.cols);
}

TEST(FrameFiles, OneViewOnly) {
  TempDir tmp("frames_one");
  FrameRenderer renderer(at_scale(2));
  const FrameFiles f = write_frames(renderer, bed_at(0.1, 90.5), tmp.path(), FrameViews::Mask);
  EXPECT_FALSE(f.photo_png);
  ASSERT_TRUE(f.mask_png);
  EXPECT_EQ(names_in(tmp.path()), (std::vector<std::string>{"t0.1000s_90.5h_mask.png"}));
}

TEST(FrameFiles, BadSnapshotWritesNothing) {
  TempDir tmp("frames_bad");
  FrameRenderer renderer(at_scale(2));
  Snapshot bad_time = bed_at(-1, 0);
  EXPECT_THROW(write_frames(renderer, bad_time, tmp.path()), InputError);
  Snapshot bad_box = bed_at(0.1, 1);
  bad_box.box_width_mm = 0;
  EXPECT_THROW(write_frames(renderer, bad_box, tmp.path()), InputError);
  Snapshot bad_disk = bed_at(0.1, 1);
  bad_disk.disks[3].radius_mm = -1;
  EXPECT_THROW(write_frames(renderer, bad_disk, tmp.path()), InputError);
  EXPECT_TRUE(names_in(tmp.path()).empty());
}

}  // namespace
}  // namespace rootdem::render
