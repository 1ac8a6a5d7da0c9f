// The distance map against OpenCV's exact transform, and against the geometry of simple shapes.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "analysis/distance_map.hpp"

namespace rootdem::analysis {
namespace {

// OpenCV's exact transform with the image's outside as background (a zero border of one pixel).
cv::Mat opencv_distance(const cv::Mat& mask, int mask_size = cv::DIST_MASK_PRECISE) {
  cv::Mat padded, d;
  cv::copyMakeBorder(mask != 0, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::distanceTransform(padded, d, cv::DIST_L2, mask_size);
  return d(cv::Rect(1, 1, mask.cols, mask.rows)).clone();
}

long differing_pixels(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat same = a == b;
  return static_cast<long>(a.total()) - cv::countNonZero(same);
}

// Masks of the kinds the pipeline meets: thin curved roots, thick blobs (seeds, discs), noise, and
// foreground touching the image's edges.
std::vector<cv::Mat> sample_masks() {
  std::vector<cv::Mat> masks;
  std::mt19937 rng(20261218);
  std::uniform_int_distribution<int> coord(-20, 340), width(1, 12), radius(1, 60);
  for (int m = 0; m < 12; ++m) {
    cv::Mat mask = cv::Mat::zeros(300 + 7 * m, 320 - 5 * m, CV_8UC1);
    for (int i = 0; i < 10; ++i)
      cv::line(mask, {coord(rng), coord(rng)}, {coord(rng), coord(rng)}, 255, width(rng));
    for (int i = 0; i < 3; ++i) cv::circle(mask, {coord(rng), coord(rng)}, radius(rng), 255, cv::FILLED);
    if (m % 3 == 0) {  // salt noise
      cv::Mat noise(mask.size(), CV_8UC1);
      cv::randu(noise, 0, 256);
      mask |= noise > 240;
    }
    masks.push_back(mask);
  }
  masks.push_back(cv::Mat(64, 80, CV_8UC1, cv::Scalar(255)));  // all foreground
  masks.push_back(cv::Mat::zeros(64, 80, CV_8UC1));            // all background
  cv::Mat dot = cv::Mat::zeros(9, 9, CV_8UC1);
  dot.at<unsigned char>(4, 4) = 1;
  masks.push_back(dot);
  cv::Mat disc = cv::Mat::zeros(1200, 1200, CV_8UC1);  // long runs
  cv::circle(disc, {600, 600}, 590, 255, cv::FILLED);
  masks.push_back(disc);
  return masks;
}

TEST(DistanceMap, EqualsOpenCVsExactTransformBitForBit) {
  for (const cv::Mat& mask : sample_masks()) {
    const cv::Mat ours = distance_to_background(mask);
    ASSERT_EQ(ours.type(), CV_32FC1);
    ASSERT_EQ(ours.size(), mask.size());
    EXPECT_EQ(differing_pixels(ours, opencv_distance(mask)), 0) << mask.cols << " x " << mask.rows;
  }
}

// Negative controls: the check above tells an approximate transform, and one that does not count
// the image's outside as background, from the exact one.
TEST(DistanceMap, EqualityCheckRejectsApproximateOrUnpaddedTransforms) {
  long approximate = 0, unpadded = 0;
  for (const cv::Mat& mask : sample_masks()) {
    const cv::Mat ours = distance_to_background(mask);
    approximate += differing_pixels(ours, opencv_distance(mask, cv::DIST_MASK_5));
    cv::Mat d;
    cv::distanceTransform(mask != 0, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    unpadded += differing_pixels(ours, d);
  }
  EXPECT_GT(approximate, 1000);
  EXPECT_GT(unpadded, 1000);
}

TEST(DistanceMap, MatchesTheGeometryOfBandsAndPoints) {
  // A horizontal band 7 px high: its centre row lies 4 px from the first background row.
  cv::Mat band = cv::Mat::zeros(40, 50, CV_8UC1);
  band.rowRange(10, 17).setTo(255);
  const cv::Mat d = distance_to_background(band);
  EXPECT_FLOAT_EQ(d.at<float>(13, 25), 4.0f);
  EXPECT_FLOAT_EQ(d.at<float>(10, 25), 1.0f);
  EXPECT_FLOAT_EQ(d.at<float>(13, 0), 1.0f);  // the image's edge is background
  EXPECT_FLOAT_EQ(d.at<float>(5, 25), 0.0f);
  // A single background pixel in a full image: distances are exact Euclidean norms.
  cv::Mat full(31, 31, CV_8UC1, cv::Scalar(255));
  full.at<unsigned char>(15, 15) = 0;
  const cv::Mat e = distance_to_background(full);
  EXPECT_FLOAT_EQ(e.at<float>(15 + 3, 15 + 4), 5.0f);  // a 3-4-5 triangle
  EXPECT_FLOAT_EQ(e.at<float>(15 + 1, 15 + 1), std::sqrt(2.0f));
}

TEST(DistanceMap, ReadsAViewOfALargerImageAndAnyMaskType) {
  cv::Mat big = cv::Mat::zeros(200, 200, CV_8UC1);
  cv::line(big, {10, 20}, {190, 170}, 255, 9);
  const cv::Mat view = big(cv::Rect(30, 40, 120, 90));
  ASSERT_FALSE(view.isContinuous());
  EXPECT_EQ(differing_pixels(distance_to_background(view), opencv_distance(view)), 0);
  cv::Mat as_float;
  big.convertTo(as_float, CV_32F, 1.0 / 255);
  EXPECT_EQ(differing_pixels(distance_to_background(as_float), distance_to_background(big)), 0);
}

}  // namespace
}  // namespace rootdem::analysis
