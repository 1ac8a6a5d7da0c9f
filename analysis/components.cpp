#include "analysis/components.hpp"

#include <opencv2/imgproc.hpp>

namespace rootdem::analysis {

int components_with_stats(cv::InputArray binary, cv::Mat& labels, cv::Mat& stats, cv::Mat& centroids) {
  return cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S, cv::CCL_BBDT);
}

}  // namespace rootdem::analysis
