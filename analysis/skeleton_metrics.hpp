#pragma once
// Length, tips, branch points and diameter of a one-pixel skeleton.
#include <opencv2/core.hpp>
#include <vector>

#include "analysis/distance_map.hpp"  // the distance maps measure_skeleton takes

namespace rootdem::analysis {

struct SkeletonMetrics {
  long pixels = 0;
  long orthogonal_links = 0;  // pairs of 4-adjacent skeleton pixels
  long diagonal_links = 0;    // diagonal pairs not already joined through a shared 4-neighbour
  // Kimura, Kikuchi & Yamasaki 1999 (Plant Soil 216:117), their eq. 6:
  // L = sqrt(Nd^2 + (Nd + No/2)^2) + No/2. Counting 1 per orthogonal and sqrt(2) per diagonal
  // step instead overestimates slanted roots by up to ~8 %; eq. 6 stays within ~3 % at any angle.
  double length_px = 0.0;
  int tips = 0;           // crossing number 1
  int branch_points = 0;  // 8-connected clusters of pixels with crossing number >= 3
  // Mean over skeleton pixels of 2 d - 1, d the Euclidean distance to the background: a centre
  // pixel of a band w px wide lies (w + 1) / 2 from the first background pixel. 0 without a
  // distance map.
  double mean_diameter_px = 0.0;
  std::vector<cv::Point> tip_points;
  std::vector<cv::Point> branch_point_centres;
};

// `distance` (CV_32F, optional) is the distance transform of the mask the skeleton came from.
SkeletonMetrics measure_skeleton(const cv::Mat& skeleton, const cv::Mat& distance = {});

// Kimura et al. 1999 eq. 6 from link counts.
double kimura_length(long orthogonal_links, long diagonal_links);

}  // namespace rootdem::analysis
