// Cut stems on root crowns, found by shape alone: a thick even ribbon from the top of the object
// to where the crown begins. Masks drawn here; the controls must find none: a stem as thin as a
// main root, a thick root with no crown, a seedling's thicker primary root, a knob too short for a
// stem, the thick crown of the second case without its stem, and a stem running off the image.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "analysis/seed_detector.hpp"
#include "analysis/skeleton_metrics.hpp"
#include "analysis/stem_detector.hpp"

namespace rootdem::analysis {
namespace {

const cv::Size kStemImageSize(500, 800);

// Thin roots fanning out downwards from `crown`.
void draw_roots(cv::Mat& m, cv::Point crown, int width) {
  cv::RNG rng(5);
  for (int i = 0; i < 9; ++i) {
    cv::Point p = crown;
    double a = CV_PI / 2 + (i - 4) * 0.22;
    for (int k = 0; k < 14; ++k) {
      a += rng.gaussian(0.08);
      const cv::Point q = p + cv::Point(cvRound(22 * std::cos(a)), cvRound(22 * std::sin(a)));
      cv::line(m, p, q, 255, width);
      p = q;
    }
  }
}

const cv::Point kCrown(250, 230);

// A stem `width` px thick from `cut` down to the crown, and thin roots fanning out below it.
cv::Mat crown_with_stem(cv::Point cut, int width) {
  cv::Mat m = cv::Mat::zeros(kStemImageSize, CV_8UC1);
  cv::line(m, cut, kCrown, 255, width);
  draw_roots(m, kCrown, 3);
  return m;
}

struct Found {
  cv::Mat stem;
  int count = 0;
};

Found find(const cv::Mat& m) {
  const cv::Mat d = distance_to_background(m);
  Found f;
  f.stem = find_cut_stems(m, d, typical_root_radius(d), {}, &f.count);
  return f;
}

double share(const cv::Mat& part, const cv::Mat& of) {
  return static_cast<double>(cv::countNonZero(part & of)) / std::max(1, cv::countNonZero(of));
}

TEST(CutStem, ThickRibbonAboveACrownIsFoundAndTheRootsKept) {
  for (double tilt : {0.0, 0.5, 1.0}) {  // upright, leaning, diagonal (rad from vertical, times 0.75)
    cv::Mat stem = cv::Mat::zeros(kStemImageSize, CV_8UC1), roots = stem.clone();
    const cv::Point crown = kCrown;
    const cv::Point cut = crown + cv::Point(cvRound(170 * std::sin(0.75 * tilt)), -cvRound(170 * std::cos(0.75 * tilt)));
    cv::line(stem, cut, crown, 255, 24);
    draw_roots(roots, crown, 3);
    const cv::Mat mask = stem | roots;
    const Found f = find(mask);
    EXPECT_EQ(f.count, 1) << "tilt " << tilt;
    const cv::Mat stem_only = stem & ~roots;
    EXPECT_GE(share(f.stem, stem_only), 0.85) << "tilt " << tilt;
    cv::Mat near_stem;
    cv::dilate(stem, near_stem, cv::getStructuringElement(cv::MORPH_ELLIPSE, {31, 31}));
    const cv::Mat far_roots = roots & ~near_stem;
    EXPECT_EQ(cv::countNonZero(f.stem & far_roots), 0) << "tilt " << tilt;
  }
}

TEST(CutStem, StemIntoAThickerRootMassIsFound) {
  // A dense crown, thicker than the stem (hemp, cassava): the stem ends where the mask swells.
  cv::Mat m = cv::Mat::zeros(kStemImageSize, CV_8UC1);
  cv::line(m, {250, 40}, {250, 220}, 255, 22);
  cv::ellipse(m, cv::Point(250, 330), cv::Size(70, 110), 0, 0, 360, 255, cv::FILLED);
  draw_roots(m, {250, 420}, 3);
  const Found f = find(m);
  EXPECT_EQ(f.count, 1);
  EXPECT_GT(cv::countNonZero(f.stem(cv::Rect(0, 40, kStemImageSize.width, 150))), 0.85 * 22 * 150);
  EXPECT_EQ(cv::countNonZero(f.stem(cv::Rect(0, 260, kStemImageSize.width, kStemImageSize.height - 260))), 0)
      << "the mass is kept";
  // Control: the same mass and roots without the stem.
  cv::Mat mass = cv::Mat::zeros(kStemImageSize, CV_8UC1);
  cv::ellipse(mass, cv::Point(250, 330), cv::Size(70, 110), 0, 0, 360, 255, cv::FILLED);
  draw_roots(mass, {250, 420}, 3);
  EXPECT_EQ(find(mass).count, 0);
}

TEST(CutStem, NoneWithoutAThickRibbonAtTheTop) {
  // The same crown with a stem no thicker than a main root, a thick root on its own (no crown
  // below it), a seedling's primary root twice as thick as its laterals.
  EXPECT_EQ(find(crown_with_stem({250, 60}, 7)).count, 0);

  cv::Mat lone = cv::Mat::zeros(kStemImageSize, CV_8UC1);
  cv::line(lone, {250, 60}, {250, 450}, 255, 24);
  cv::line(lone, {100, 100}, {120, 500}, 255, 3);  // thin roots elsewhere set the typical radius
  cv::line(lone, {400, 100}, {380, 500}, 255, 3);
  EXPECT_EQ(find(lone).count, 0);

  cv::Mat seedling = cv::Mat::zeros(kStemImageSize, CV_8UC1);
  cv::line(seedling, {250, 40}, {260, 560}, 255, 6);
  for (int y = 100; y < 500; y += 40) cv::line(seedling, {253, y}, {(y / 40) % 2 ? 380 : 120, y + 60}, 255, 3);
  EXPECT_EQ(find(seedling).count, 0);

  // A thick knob on the crown, two of its widths long: a seed's shape, not a stem's.
  EXPECT_EQ(find(crown_with_stem({250, 186}, 24)).count, 0);

  // A crown whose stem runs off the image's top: a frame's bar looks the same.
  EXPECT_EQ(find(crown_with_stem({250, 0}, 24)).count, 0);
}

TEST(CutStem, FoundWhenARootOfTheCrownReachesTheImagesEdge) {
  cv::Mat m = crown_with_stem({250, 60}, 24);
  cv::line(m, kCrown, {kStemImageSize.width - 1, 300}, 255, 3);  // one root runs off the right edge
  EXPECT_EQ(find(m).count, 1);
}

}  // namespace
}  // namespace rootdem::analysis
