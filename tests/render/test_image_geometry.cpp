// The mm -> pixel transform and the limits on scale and image size (no GL).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "render/image_geometry.hpp"
#include "tests/support/render_builders.hpp"

namespace rootdem::render {
namespace {

using testing::empty_box;
using testing::at_scale;

std::string input_error_of(const Snapshot& snap, const RenderOptions& o) {
  try {
    image_geometry(snap, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ImageGeometry, SizeAndOrientation) {
  const auto g = image_geometry(empty_box(200, 250, 240), at_scale(10));
  EXPECT_EQ(g.width_px, 2000);
  EXPECT_EQ(g.height_px, 2500);
  EXPECT_DOUBLE_EQ(g.x_px(0), 0);
  EXPECT_DOUBLE_EQ(g.x_px(200), 2000);
  EXPECT_DOUBLE_EQ(g.y_px(250), 0);  // box top is image row 0
  EXPECT_DOUBLE_EQ(g.y_px(0), 2500);
  EXPECT_DOUBLE_EQ(g.y_px(12.5), 2375);
}

TEST(ImageGeometry, MarginShiftsBothAxes) {
  RenderOptions o = at_scale(4);
  o.margin_mm = 5;
  const auto g = image_geometry(empty_box(20, 10, 8), o);
  EXPECT_EQ(g.width_px, 120);
  EXPECT_EQ(g.height_px, 80);
  EXPECT_DOUBLE_EQ(g.x_px(0), 20);
  EXPECT_DOUBLE_EQ(g.y_px(10), 20);
  EXPECT_DOUBLE_EQ(g.y_px(0), 60);
}

TEST(ImageGeometry, ZeroNegativeAndAbsurdScalesAreRefusedWithTheRange) {
  const auto box = empty_box(20, 20, 10);
  for (double s : {0.0, -1.0, 0.49, 50.01, 1e9, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity()}) {
    const std::string msg = input_error_of(box, at_scale(s));
    EXPECT_NE(msg.find("allowed 0.5-50 px/mm"), std::string::npos) << s << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}

TEST(ImageGeometry, ImageTooLargeNamesTheScaleThatFits) {
  const std::string msg = input_error_of(empty_box(200, 250, 240), at_scale(50));
  EXPECT_NE(msg.find("10000 x 12500 px"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scale up to 35.7 px/mm"), std::string::npos) << msg;
  EXPECT_NE(input_error_of(empty_box(400, 10, 5), at_scale(50)).find("16384 px a side"), std::string::npos);
}

TEST(ImageGeometry, DegenerateBoxIsRefused) {
  EXPECT_NE(input_error_of(empty_box(0, 0, 0), at_scale(10)).find("snapshot box 0 x 0 mm"), std::string::npos);
  EXPECT_FALSE(input_error_of(empty_box(-5, 10, 0), at_scale(10)).empty());
  EXPECT_FALSE(input_error_of(empty_box(10, std::nan(""), 0), at_scale(10)).empty());
  EXPECT_NE(input_error_of(empty_box(0.5, 0.5, 0), at_scale(0.5)).find("at least 1 px"), std::string::npos);
}

TEST(ImageGeometry, BadMarginIsRefused) {
  RenderOptions o;
  o.margin_mm = -1;
  EXPECT_THROW(validate(o), InputError);
  o.margin_mm = 0;
  EXPECT_NO_THROW(validate(o));
}

}  // namespace
}  // namespace rootdem::render
