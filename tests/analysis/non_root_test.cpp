// Things in a root photograph that are not roots, one kind per test, drawn where the test knows
// it: segmentation must drop each for the right reason and keep the roots. Each test also runs
// with that detector turned off (or the object moved so its rule cannot apply) and checks that the
// object is then kept: the check can fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "analysis/analyze.hpp"
#include "analysis/segmentation.hpp"
#include "tests/analysis/synthetic_scene.hpp"

namespace rootdem::analysis {
namespace {

using testing::Background;
using testing::Scene;
using testing::SceneRoots;

// Small images: these tests also run under ASan.
const cv::Size kSize(480, 640);

// Kept pixels within the object's pixels grown by 2 px.
int kept_on(const Segmentation& s, const cv::Mat& object) {
  cv::Mat near;
  cv::dilate(object, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  return cv::countNonZero(s.mask & near);
}

// Share of the object's removed pixels that carry `why`.
double share_removed_as(const Segmentation& s, const cv::Mat& object, RemovalReason why) {
  const cv::Mat removed_here = (s.removed != 0) & (object != 0);
  const int all = cv::countNonZero(removed_here);
  if (all == 0) return 0.0;
  return static_cast<double>(cv::countNonZero(removed_here & (s.removed == static_cast<int>(why)))) / all;
}

cv::Mat empty_like(const Scene& s) { return cv::Mat::zeros(s.photo.size(), CV_8UC1); }


void expect_roots_kept(const Scene& scene, const Segmentation& s, double min_recall = 0.95) {
  EXPECT_GE(testing::centreline_recall(scene.roots, s.mask), min_recall);
}

// Grain over the finished scene, so the distractors look photographed too. With
// ROOTDEM_TEST_IMAGES=DIR the scene is then written there as `name`.png, to look at it (rootdem
// analyze --debug).
void photograph(Scene& scene, unsigned grain_seed, const std::string& name) {
  testing::add_grain(scene.photo, grain_seed);
  if (const char* dir = std::getenv("ROOTDEM_TEST_IMAGES"); dir && *dir)
    cv::imwrite(std::string(dir) + "/" + name + ".png", scene.photo);
}

struct DropCheck {
  std::optional<RemovalReason> reason = std::nullopt;  // what at least half of the object's removed pixels carry
  double min_root_recall = 0.95;
  int min_kept_without_rules = 100;  // px of the object kept under `without_rules`
};

// The check of every distractor: segmented with the default rules none of `object` is kept while
// the roots are; the negative control `without_rules` (the responsible rules off) keeps it, so it
// was those rules that dropped it. Returns the default segmentation for further checks.
Segmentation expect_dropped(const Scene& scene, const cv::Mat& object, const SegmentationOptions& without_rules,
                            const DropCheck& check = {}) {
  const Segmentation s = segment_roots(scene.photo);
  EXPECT_EQ(kept_on(s, object), 0);
  if (check.reason) {
    EXPECT_GE(share_removed_as(s, object, *check.reason), 0.5);
  }
  expect_roots_kept(scene, s, check.min_root_recall);
  EXPECT_GT(kept_on(segment_roots(scene.photo, without_rules), object), check.min_kept_without_rules);
  return s;
}

TEST(NonRoot, ScanEdgeAcrossTheFullWidthIsDropped) {
  Scene scene = testing::make_scene(kSize, Background::grey_scan, {}, 0.12);
  // A scan's top and bottom edges: dark bands a few pixels inside the image, full width.
  cv::Mat edge = empty_like(scene);
  cv::rectangle(edge, cv::Rect(0, 6, kSize.width, 4), 255, cv::FILLED);
  cv::rectangle(edge, cv::Rect(0, kSize.height - 12, kSize.width, 3), 255, cv::FILLED);
  scene.photo.setTo(scene.root, edge);
  photograph(scene, 1, "scan_edge");
  // Negative control: without the border and straight-edge rules the bands are kept.
  SegmentationOptions off;
  off.remove_border_objects = false;
  off.non_roots.straight_edges = false;
  expect_dropped(scene, edge, off);
}

TEST(NonRoot, TrayFrameAndWhatLiesBeyondAreDropped) {
  Scene scene = testing::make_scene(kSize, Background::grey_scan, {}, 0.14);
  // A plate in a black tray: everything outside a rounded rectangle 40 px in is frame, with a
  // bright strip (the scanner lid) beyond it.
  cv::Mat frame(kSize, CV_8UC1, cv::Scalar(255));
  cv::rectangle(frame, cv::Rect(40, 40, kSize.width - 80, kSize.height - 80), 0, cv::FILLED);
  scene.photo.setTo(cv::Scalar(25, 25, 25), frame);
  cv::rectangle(scene.photo, cv::Rect(0, 0, kSize.width, 14), cv::Scalar(235, 235, 235), cv::FILLED);
  cv::rectangle(scene.photo, cv::Rect(18, 60, 6, kSize.height - 120), cv::Scalar(235, 235, 235), cv::FILLED);
  photograph(scene, 2, "tray_frame");
  // Negative control: searched everywhere, and without the edge rules, the frame's rim passes for
  // a root.
  SegmentationOptions off;
  off.non_roots.frames = false;
  off.non_roots.straight_edges = false;
  off.remove_border_objects = false;
  const Segmentation s = expect_dropped(scene, frame, off);
  EXPECT_FALSE(s.substrate.empty());
  EXPECT_EQ(s.polarity, Polarity::dark);
}

TEST(NonRoot, CalibrationDiscWholeOrCutIsDroppedAndGivesTheScale) {
  Scene scene = testing::make_scene(kSize, Background::blue_paper);
  cv::Mat disc = empty_like(scene), half = empty_like(scene);
  cv::circle(disc, {360, 120}, 36, 255, cv::FILLED, cv::LINE_AA);
  cv::circle(half, {0, 420}, 30, 255, cv::FILLED, cv::LINE_AA);  // cut by the left border
  scene.photo.setTo(cv::Scalar(245, 245, 245), disc | half);
  photograph(scene, 3, "disc");
  const Segmentation s = segment_roots(scene.photo);
  EXPECT_EQ(kept_on(s, disc), 0);
  EXPECT_EQ(kept_on(s, half), 0);
  ASSERT_GE(s.discs.size(), 1u);
  EXPECT_FALSE(s.discs.front().cut_by_border);
  // The drawn disc's diameter, from its area (setTo paints every pixel the anti-aliased circle
  // touches).
  const double drawn = 2.0 * std::sqrt(cv::countNonZero(disc) / CV_PI);
  EXPECT_NEAR(s.discs.front().diameter_px, drawn, 0.5);
  EXPECT_NEAR(s.discs.front().centre.x, 360.0, 1.0);
  expect_roots_kept(scene, s);
  // The scale from the disc: `drawn` px across for 10 mm.
  AnalysisOptions o;
  o.marker_diameter_mm = 10.0;
  const Analysis a = analyze_pixels(scene.photo, o);
  ASSERT_TRUE(a.measurement.px_per_mm);
  EXPECT_EQ(a.measurement.px_per_mm_source, "marker");
  EXPECT_NEAR(*a.measurement.px_per_mm, drawn / 10.0, 0.05);
  // Negative control: a square patch of the same area is no disc.
  Scene square = testing::make_scene(kSize, Background::blue_paper);
  cv::rectangle(square.photo, cv::Rect(328, 88, 64, 64), cv::Scalar(245, 245, 245), cv::FILLED);
  testing::add_grain(square.photo, 3);
  EXPECT_TRUE(segment_roots(square.photo).discs.empty());
}

TEST(NonRoot, RulerAndLabelWithTextAreDropped) {
  Scene scene = testing::make_scene(kSize, Background::blue_paper);
  cv::Mat ruler = empty_like(scene), label = empty_like(scene);
  cv::rectangle(ruler, cv::Rect(kSize.width - 60, 60, 26, 420), 255, cv::FILLED);
  cv::rectangle(label, cv::Rect(40, 520, 150, 50), 255, cv::FILLED);
  scene.photo.setTo(cv::Scalar(240, 240, 240), ruler | label);
  for (int y = 70; y < 470; y += 10)
    cv::line(scene.photo, {kSize.width - 60, y}, {kSize.width - 60 + (y % 50 ? 8 : 14), y}, cv::Scalar(20, 20, 20), 1);
  cv::putText(scene.photo, "OSR 12", {50, 555}, cv::FONT_HERSHEY_SIMPLEX, 0.9, cv::Scalar(20, 20, 20), 2);
  photograph(scene, 4, "ruler_label");
  // Negative control: without the label rules (rectangles, and rows of letters) they are kept.
  SegmentationOptions off;
  off.non_roots.labels = false;
  off.non_roots.handwriting = false;
  const Segmentation s = expect_dropped(scene, ruler | label, off, {.reason = RemovalReason::label});
  EXPECT_EQ(kept_on(s, ruler), 0);
  EXPECT_EQ(kept_on(s, label), 0);
}

TEST(NonRoot, HandwritingOnTheSubstrateIsDropped) {
  Scene scene = testing::make_scene(kSize, Background::grey_scan, {}, 0.1);
  // Dark pen strokes, like the roots, written on the scan's paper away from them.
  cv::Mat writing = empty_like(scene);
  cv::putText(writing, "Col-0 day 7", {30, 600}, cv::FONT_HERSHEY_SCRIPT_SIMPLEX, 1.0, 255, 2, cv::LINE_AA);
  scene.photo.setTo(scene.root, writing > 128);
  photograph(scene, 5, "handwriting");
  SegmentationOptions off;
  off.non_roots.handwriting = false;
  expect_dropped(scene, writing > 128, off, {.min_kept_without_rules = 0});
}

// What grows from the top of the root: drawn into its own mask around the root's first point.
struct AtTheRootsTop {
  const char* name;
  Background background;
  double top_fraction;  // where the main root starts
  void (*draw)(cv::Mat& mask, cv::Point2d base);
  cv::Scalar colour;
  unsigned grain_seed;
  bool NonRootOptions::*rule;
  RemovalReason reason;
};

// GoogleTest names each case by this (and not by its bytes, which hold addresses).
void PrintTo(const AtTheRootsTop& thing, std::ostream* out) { *out << thing.name; }

void draw_seed(cv::Mat& mask, cv::Point2d base) {
  cv::ellipse(mask, cv::Point(cvRound(base.x), cvRound(base.y) - 10), {22, 15}, 20, 0, 360, 255, cv::FILLED, cv::LINE_AA);
}

void draw_shoot(cv::Mat& mask, cv::Point2d base) {
  const std::vector<cv::Point2d> stem{base, base + cv::Point2d(5, -60), base + cv::Point2d(-10, -150)};
  testing::draw_polyline(mask, stem, 255, 7);
  cv::ellipse(mask, cv::Point(cvRound(base.x) - 30, cvRound(base.y) - 150), {28, 9}, -15, 0, 360, 255, cv::FILLED);
}

// A cut stem, four main-root widths thick and as dark as the roots (a woody stem on a crown). The
// line filter sees it as a rim around an inside it fills only up to a large seed's area
// (segmentation.cpp), so it is drawn about eight of its radii long.
void draw_stem(cv::Mat& mask, cv::Point2d base) {
  const std::vector<cv::Point2d> stem{base, base + cv::Point2d(4, -50), base + cv::Point2d(12, -100)};
  testing::draw_polyline(mask, stem, 255, 24);
}

class AtTheTopOfTheRoot : public ::testing::TestWithParam<AtTheRootsTop> {};

TEST_P(AtTheTopOfTheRoot, IsDropped) {
  const AtTheRootsTop& thing = GetParam();
  Scene scene = testing::make_scene(kSize, thing.background, {}, thing.top_fraction);
  cv::Mat mask = empty_like(scene);
  thing.draw(mask, scene.roots[0].front());
  scene.photo.setTo(thing.colour, mask);
  photograph(scene, thing.grain_seed, thing.name);
  SegmentationOptions off;
  off.non_roots.*thing.rule = false;
  expect_dropped(scene, mask, off, {.reason = thing.reason, .min_root_recall = 0.93});
}

INSTANTIATE_TEST_SUITE_P(
    NonRoot, AtTheTopOfTheRoot,
    ::testing::Values(
        // A pale tan seed coat.
        AtTheRootsTop{"seed", Background::blue_paper, 0.15, draw_seed, cv::Scalar(150, 190, 215), 6,
                      &NonRootOptions::seeds, RemovalReason::seed},
        // A green stem with a leaf.
        AtTheRootsTop{"shoot", Background::grey_scan, 0.3, draw_shoot, cv::Scalar(40, 150, 60), 7,
                      &NonRootOptions::shoots, RemovalReason::shoot},
        // A stem of the roots' own colour: only its shape and place tell it apart.
        AtTheRootsTop{"stem", Background::grey_scan, 0.3, draw_stem, cv::Scalar(70, 70, 70), 8,
                      &NonRootOptions::stems, RemovalReason::stem}),
    [](const ::testing::TestParamInfo<AtTheRootsTop>& info) { return std::string(info.param.name); });

TEST(NonRoot, ExcludeAboveYAndRoiDropWhatNoRuleCanKnow) {
  Scene scene = testing::make_scene(kSize, Background::blue_paper, {}, 0.3);
  // A root-like thread of debris above the plant.
  cv::Mat thread = empty_like(scene);
  testing::draw_polyline(thread, {{60, 40}, {200, 70}, {300, 60}, {420, 90}}, 255, 3);
  scene.photo.setTo(scene.root, thread);
  photograph(scene, 8, "exclude");
  EXPECT_GT(kept_on(segment_roots(scene.photo), thread), 100);  // no rule knows it
  SegmentationOptions o;
  o.exclude_above_y_px = 150;
  const Segmentation s = segment_roots(scene.photo, o);
  EXPECT_EQ(kept_on(s, thread), 0);
  EXPECT_GE(share_removed_as(s, thread, RemovalReason::excluded), 0.9);
  expect_roots_kept(scene, s);
}

TEST(NonRoot, FaintThinLateralsAreFound) {
  // Laterals 2 px wide at a third of the main root's contrast (RootNav-like seedlings).
  SceneRoots r;
  r.lateral_width_px = 2.0;
  r.lateral_contrast = 0.33;
  r.laterals = 12;
  Scene scene = testing::make_scene(kSize, Background::blue_paper, r);
  photograph(scene, 9, "faint");
  const Segmentation s = segment_roots(scene.photo);
  const std::vector<std::vector<cv::Point2d>> laterals(scene.roots.begin() + 1, scene.roots.end());
  EXPECT_GE(testing::centreline_recall(laterals, s.mask), 0.9);
  EXPECT_GE(testing::centreline_recall({scene.roots[0]}, s.mask), 0.97);
  // Negative control: at a tenth of the contrast they sink into the grain.
  r.lateral_contrast = 0.08;
  Scene faint = testing::make_scene(kSize, Background::blue_paper, r);
  testing::add_grain(faint.photo, 9);
  const std::vector<std::vector<cv::Point2d>> lost(faint.roots.begin() + 1, faint.roots.end());
  EXPECT_LT(testing::centreline_recall(lost, segment_roots(faint.photo).mask), 0.5);
}

}  // namespace
}  // namespace rootdem::analysis
