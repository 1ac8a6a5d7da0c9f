// The force-chain view on hand-made snapshots with known forces: each segment lies on the line
// between the two centres, its ink across equals its width (max width × F / F_scale), its colour
// is the colour map at F / F_scale; weaker contacts lie under stronger ones, the root over all;
// the colour bar shows the map; bad options and contacts are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "render/colour_map.hpp"
#include "render/force_legend.hpp"
#include "render/force_view.hpp"
#include "render/frame_renderer.hpp"
#include "tests/support/render_builders.hpp"

namespace rootdem::render {
namespace {

using testing::add_disk;
using testing::empty_box;

constexpr double kScale = 10;  // px/mm

RenderOptions options() {
  RenderOptions o;
  o.scale_px_per_mm = kScale;
  return o;
}

ForceViewOptions force_options() {
  ForceViewOptions f;
  f.force_scale_N = 0.2;
  f.max_width_mm = 1.0;  // 10 px at the force scale
  f.colour_bar = false;
  return f;
}

void add_contact(Snapshot& s, std::uint32_t a, std::uint32_t b, float normal_N, ContactKind kind = ContactKind::SoilSoil) {
  SnapshotContact c;
  c.a = a;
  c.b = b;
  c.normal_N = normal_N;
  c.kind = kind;
  s.contacts.push_back(c);
}

// Two touching 2 mm grains at (10, 10) and (14, 10) mm in a 30 × 20 mm box.
Snapshot pair(float normal_N) {
  Snapshot s = empty_box(30, 20, 19);
  add_disk(s, 10, 10, 2, DiskKind::Soil);
  add_disk(s, 14, 10, 2, DiskKind::Soil);
  add_contact(s, 0, 1, normal_N);
  return s;
}

// Coverage of the segment colour over the grain colour at a pixel, from the channel in which the
// two differ most.
double coverage(const cv::Mat& img, int row, int col, const Rgb8& seg, const cv::Vec3b& under) {
  const double segment[3] = {double(seg.b), double(seg.g), double(seg.r)};
  int k = 0;
  for (int c = 1; c < 3; ++c)
    if (std::fabs(segment[c] - under[c]) > std::fabs(segment[k] - under[k])) k = c;
  return (img.at<cv::Vec3b>(row, col)[k] - under[k]) / (segment[k] - under[k]);
}

struct Profile {
  double ink = 0;       // Σ coverage down the column
  double centre = 0;    // coverage-weighted mean row centre (px, y down)
};

Profile column_profile(const cv::Mat& img, int col, const Rgb8& seg, const cv::Vec3b& under, int row0, int row1) {
  Profile p;
  double w = 0;
  for (int r = row0; r < row1; ++r) {
    const double c = coverage(img, r, col, seg, under);
    p.ink += c;
    w += c * (r + 0.5);
  }
  p.centre = w / p.ink;
  return p;
}

TEST(ForceView, SegmentLiesBetweenTheCentresWithItsForceWidthAndColour) {
  FrameRenderer r(options());
  const ForceViewOptions f = force_options();
  const cv::Mat empty = r.forces(pair(0), f);     // no force: the grains alone
  const cv::Vec3b grain = empty.at<cv::Vec3b>(100, 110);
  for (double fraction : {0.25, 0.5, 0.8}) {
    const cv::Mat img = r.forces(pair(static_cast<float>(fraction * f.force_scale_N)), f);
    const Rgb8 colour = colour_at(f.colour_map, fraction);
    // Column x = 11 mm, inside the first grain (rows 83-117); the centres' line is row 100 (y = 10 mm).
    const Profile p = column_profile(img, 110, colour, grain, 90, 111);  // inside the grain
    EXPECT_NEAR(p.ink, fraction * 10.0, 0.15) << "width ∝ force at " << fraction;
    EXPECT_NEAR(p.centre, 100.0, 0.05);
    // Fully covered centre pixels carry the colour map's colour.
    const cv::Vec3b centre = img.at<cv::Vec3b>(100, 110);
    EXPECT_NEAR(centre[2], colour.r, 1);
    EXPECT_NEAR(centre[1], colour.g, 1);
    EXPECT_NEAR(centre[0], colour.b, 1);
    // The segment ends at the centres (round caps of its half width), not beyond.
    const int half = static_cast<int>(std::ceil(fraction * 5.0)) + 1;
    EXPECT_EQ(img.at<cv::Vec3b>(100, 100 - half - 1), grain) << "left of the first centre";
    EXPECT_EQ(img.at<cv::Vec3b>(100, 140 + half + 1), empty.at<cv::Vec3b>(100, 140 + half + 1));
    EXPECT_NE(img.at<cv::Vec3b>(100, 139), empty.at<cv::Vec3b>(100, 139)) << "reaches the second centre";
  }
}

TEST(ForceView, ForcesAboveTheScaleSaturateAndHairlinesKeepTheirInk) {
  FrameRenderer r(options());
  const ForceViewOptions f = force_options();
  const cv::Vec3b grain = r.forces(pair(0), f).at<cv::Vec3b>(100, 110);
  const cv::Mat strong = r.forces(pair(3 * float(f.force_scale_N)), f);
  const Profile ps = column_profile(strong, 110, colour_at(f.colour_map, 1.0), grain, 90, 111);
  EXPECT_NEAR(ps.ink, 10.0, 0.15) << "full width at and above the scale";
  // A contact at 5 % of the scale is 0.5 px wide: one pixel row at half opacity, ink 0.5.
  const cv::Mat thin = r.forces(pair(0.05f * float(f.force_scale_N)), f);
  const Profile pt = column_profile(thin, 110, colour_at(f.colour_map, 0.05), grain, 90, 111);
  EXPECT_NEAR(pt.ink, 0.5, 0.1);
  EXPECT_NEAR(segment_width_px(0.05 * f.force_scale_N, f, r.geometry(pair(0))), 0.5, 1e-12);
  EXPECT_EQ(segment_width_px(-1.0, f, r.geometry(pair(0))), 0.0);
}

TEST(ForceView, QuadsDrawTheSamePixelsAsPointSprites) {
  Snapshot s = pair(0.13f);
  add_disk(s, 20, 6, 1, DiskKind::Soil);
  add_contact(s, 1, 2, 0.04f);                       // diagonal
  add_contact(s, 2, 2, 0.3f, ContactKind::Wall);     // to the floor, saturated
  RenderOptions q = options();
  q.force_quads = true;
  FrameRenderer points(options()), quads(q);
  const ForceViewOptions f = force_options();
  EXPECT_LE(cv::norm(points.forces(s, f), quads.forces(s, f), cv::NORM_INF), 1.0);
}

TEST(ForceView, TensileAndZeroContactsAreNotDrawn) {
  FrameRenderer r(options());
  const ForceViewOptions f = force_options();
  const cv::Mat none = r.forces(pair(0), f);
  EXPECT_EQ(cv::norm(none, r.forces(pair(-0.05f), f), cv::NORM_INF), 0) << "a pulling dashpot is not a chain";
  std::vector<SegmentInstance> segs;
  build_force_segments(pair(-0.05f), r.geometry(pair(0)), f, segs);
  EXPECT_TRUE(segs.empty());
}

TEST(ForceView, StrongerChainsLieOnTopAndTheRootOverAll) {
  // A cross: a weak horizontal and a strong vertical contact through (15, 10) mm, listed strong
  // first, so the order must come from the forces.
  Snapshot s = empty_box(30, 20, 19);
  add_disk(s, 11, 10, 1, DiskKind::Soil);
  add_disk(s, 19, 10, 1, DiskKind::Soil);
  add_disk(s, 15, 6, 1, DiskKind::Soil);
  add_disk(s, 15, 14, 1, DiskKind::Soil);
  const ForceViewOptions f = force_options();
  add_contact(s, 2, 3, 0.18f);
  add_contact(s, 0, 1, 0.06f);
  FrameRenderer r(options());
  const cv::Mat img = r.forces(s, f);
  const Rgb8 strong = colour_at(f.colour_map, 0.9);
  const cv::Vec3b at = img.at<cv::Vec3b>(100, 150);  // the crossing
  EXPECT_NEAR(at[1], strong.g, 1);
  EXPECT_NEAR(at[2], strong.r, 1);
  // A root element over the crossing hides both.
  add_disk(s, 15, 10, 1.5, DiskKind::Root);
  const cv::Mat covered = r.forces(s, f);
  const cv::Vec3b root = covered.at<cv::Vec3b>(100, 150);
  EXPECT_NEAR(root[2], std::lround(kRootColour.r * 255), 1);
  EXPECT_NEAR(root[1], std::lround(kRootColour.g * 255), 1);
}

TEST(ForceView, WallContactRunsFromTheCentreToTheWall) {
  Snapshot s = empty_box(30, 20, 19);
  add_disk(s, 5, 1.5, 1.5, DiskKind::Soil);
  add_contact(s, 0, 2, 0.2f, ContactKind::Wall);  // the floor
  FrameRenderer r(options());
  ForceViewOptions f = force_options();
  const cv::Mat img = r.forces(s, f);
  const Rgb8 top = colour_at(f.colour_map, 1.0);
  // x = 5 mm is column 50; the floor is row 200, the centre row 185.
  for (int row : {187, 192, 197}) EXPECT_NEAR(img.at<cv::Vec3b>(row, 50)[1], top.g, 1) << row;
  f.wall_contacts = false;
  const cv::Mat without = r.forces(s, f);
  EXPECT_GT(std::abs(int(without.at<cv::Vec3b>(192, 50)[1]) - int(top.g)), 50);
}

TEST(ForceView, ColourBarShowsTheMapFromZeroToTheScale) {
  FrameRenderer r(options());
  ForceViewOptions f = force_options();
  f.colour_bar = true;
  Snapshot s = empty_box(100, 60, 50);
  const cv::Mat img = r.forces(s, f);
  const ImageGeometry g = r.geometry(s);
  const cv::Rect bar = force_colour_bar_rect(g);
  ASSERT_GT(bar.width, 20);
  ASSERT_TRUE((bar & cv::Rect(0, 0, img.cols, img.rows)) == bar);
  for (double at : {0.0, 0.5, 1.0}) {
    const int col = bar.x + std::min(bar.width - 1, static_cast<int>(at * bar.width));
    const Rgb8 c = colour_at(f.colour_map, (col - bar.x + 0.5) / bar.width);
    const cv::Vec3b px = img.at<cv::Vec3b>(bar.y + bar.height / 2, col);
    EXPECT_EQ(px, cv::Vec3b(c.b, c.g, c.r)) << at;
  }
}

TEST(ForceView, BadOptionsAndContactsAreRefused) {
  FrameRenderer r(options());
  ForceViewOptions f = force_options();
  f.force_scale_N = 0;
  EXPECT_THROW(r.forces(pair(0.1f), f), InputError);
  f = force_options();
  f.max_width_mm = std::nan("");
  EXPECT_THROW(r.forces(pair(0.1f), f), InputError);
  Snapshot s = pair(0.1f);
  s.contacts[0].b = 9;
  EXPECT_THROW(r.forces(s, force_options()), InputError);
  s = pair(0.1f);
  s.contacts[0].kind = ContactKind::Wall;
  s.contacts[0].b = 4;
  EXPECT_THROW(r.forces(s, force_options()), InputError);
  EXPECT_THROW(parse_colour_map("jet"), InputError);
}

TEST(ForceView, RunScaleIsThe99thPercentileRoundedUp) {
  std::vector<float> f(99, 0.03f);
  f.push_back(5.0f);  // one extreme contact does not set the scale
  EXPECT_DOUBLE_EQ(force_scale_for(f), 0.05);
  std::vector<float> g;
  for (int i = 1; i <= 100; ++i) g.push_back(0.001f * float(i));
  EXPECT_NEAR(force_scale_for(g), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(force_scale_for(std::vector<float>{0.0f, -1.0f}), 1.0);
  EXPECT_NEAR(force_scale_for(std::vector<float>{0.2f}), 0.2, 1e-7);
}

TEST(ColourMap, EndsAreTheTabulatedOnesAndLightnessRises) {
  const Rgb8 v0 = colour_at(ColourMap::Viridis, 0), v1 = colour_at(ColourMap::Viridis, 1);
  EXPECT_EQ(v0.r, 68);  // #440154
  EXPECT_EQ(v0.g, 1);
  EXPECT_EQ(v0.b, 84);
  EXPECT_EQ(v1.r, 253);  // #fde725
  EXPECT_EQ(v1.g, 231);
  EXPECT_EQ(v1.b, 37);
  const Rgb8 c0 = colour_at(ColourMap::Cividis, 0);
  EXPECT_EQ(c0.r, 0);  // #00224e
  EXPECT_EQ(c0.g, 34);
  EXPECT_EQ(c0.b, 78);
  for (ColourMap m : {ColourMap::Viridis, ColourMap::Cividis}) {
    const auto& t = colour_table(m);
    auto luma = [](const Rgb8& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
    for (std::size_t i = 8; i < t.size(); i += 8) EXPECT_GT(luma(t[i]), luma(t[i - 8])) << i;
  }
}

}  // namespace
}  // namespace rootdem::render
