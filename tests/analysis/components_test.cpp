// The analysis's labelling against OpenCV's default one: the same labels, statistics and
// centroids on masks of roots and specks, on one thread and on all; the control, 4-connectivity,
// labels the same masks differently.
#include <gtest/gtest.h>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "analysis/components.hpp"

namespace rootdem::analysis {
namespace {

cv::Mat roots_and_specks(int seed) {
  cv::Mat m = cv::Mat::zeros(701, 903, CV_8UC1);  // odd sides: the block algorithms' last row and column
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  for (int i = 0; i < 30; ++i)
    cv::line(m, {rng.uniform(0, 903), rng.uniform(0, 701)}, {rng.uniform(0, 903), rng.uniform(0, 701)}, 255, rng.uniform(1, 9));
  for (int i = 0; i < 4000; ++i) m.at<unsigned char>(rng.uniform(0, 701), rng.uniform(0, 903)) = 255;
  return m;
}

int differing(const cv::Mat& a, const cv::Mat& b) { return a.size() != b.size() ? -1 : cv::countNonZero(a != b); }

TEST(Components, SameAsOpenCVsDefaultLabelling) {
  const int threads = cv::getNumThreads();
  int control_differs = 0;
  for (int n_threads : {1, threads}) {
    cv::setNumThreads(n_threads);
    for (int seed : {1, 2, 3}) {
      const cv::Mat m = roots_and_specks(seed);
      cv::Mat labels, stats, centroids, ref_labels, ref_stats, ref_centroids;
      const int n = components_with_stats(m, labels, stats, centroids);
      const int ref = cv::connectedComponentsWithStats(m, ref_labels, ref_stats, ref_centroids, 8, CV_32S);
      EXPECT_EQ(n, ref);
      EXPECT_EQ(differing(labels, ref_labels), 0);
      EXPECT_EQ(differing(stats, ref_stats), 0);
      EXPECT_EQ(cv::norm(centroids, ref_centroids, cv::NORM_INF), 0.0);
      cv::Mat four, four_stats, four_centroids;
      cv::connectedComponentsWithStats(m, four, four_stats, four_centroids, 4, CV_32S);
      control_differs += differing(labels, four) != 0;
    }
  }
  cv::setNumThreads(threads);
  EXPECT_GT(control_differs, 0) << "control: 4-connected labels must differ";
}

}  // namespace
}  // namespace rootdem::analysis
