#include "analysis/skeleton_metrics.hpp"

#include <cmath>
#include <vector>
#include <opencv2/imgproc.hpp>

#include "analysis/skeleton.hpp"

namespace rootdem::analysis {

double kimura_length(long orthogonal_links, long diagonal_links) {
  const double no = static_cast<double>(orthogonal_links);
  const double nd = static_cast<double>(diagonal_links);
  return std::sqrt(nd * nd + (nd + no / 2.0) * (nd + no / 2.0)) + no / 2.0;
}

SkeletonMetrics measure_skeleton(const cv::Mat& s, const cv::Mat& distance) {
  SkeletonMetrics m;
  auto on = [&](int x, int y) { return x >= 0 && y >= 0 && x < s.cols && y < s.rows && s.at<unsigned char>(y, x) != 0; };
  std::vector<cv::Point> junctions;
  double diameter_sum = 0.0;
  for (int y = 0; y < s.rows; ++y) {
    const auto* row = s.ptr<unsigned char>(y);
    for (int x = 0; x < s.cols; ++x) {
      if (!row[x]) continue;
      ++m.pixels;
      // Each link is counted once, from its left/upper end.
      if (on(x + 1, y)) ++m.orthogonal_links;
      if (on(x, y + 1)) ++m.orthogonal_links;
      if (on(x + 1, y + 1) && !on(x + 1, y) && !on(x, y + 1)) ++m.diagonal_links;
      if (on(x - 1, y + 1) && !on(x - 1, y) && !on(x, y + 1)) ++m.diagonal_links;
      const int c = crossing_number(s, x, y);
      if (c == 1) m.tip_points.emplace_back(x, y);
      if (c >= 3) junctions.emplace_back(x, y);
      if (!distance.empty()) diameter_sum += 2.0 * distance.at<float>(y, x) - 1.0;
    }
  }
  m.length_px = kimura_length(m.orthogonal_links, m.diagonal_links);
  m.tips = static_cast<int>(m.tip_points.size());
  if (!distance.empty() && m.pixels > 0) m.mean_diameter_px = std::max(0.0, diameter_sum / static_cast<double>(m.pixels));
  // Junction pixels that touch (8-connected) are one branch point: clustered by union-find over
  // the few junction pixels (they arrive in raster order, so a neighbour above or to the left has
  // already been seen).
  std::vector<int> parent(junctions.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i)
      i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  };
  for (std::size_t i = 0; i < junctions.size(); ++i)
    for (std::size_t j = i; j-- > 0;) {
      if (junctions[i].y - junctions[j].y > 1) break;
      if (std::abs(junctions[i].x - junctions[j].x) <= 1) parent[static_cast<std::size_t>(find(static_cast<int>(i)))] = find(static_cast<int>(j));
    }
  std::vector<cv::Point2d> sum(junctions.size(), cv::Point2d(0, 0));
  std::vector<int> count(junctions.size(), 0);
  for (std::size_t i = 0; i < junctions.size(); ++i) {
    const auto r = static_cast<std::size_t>(find(static_cast<int>(i)));
    sum[r] += cv::Point2d(junctions[i]);
    ++count[r];
  }
  for (std::size_t r = 0; r < junctions.size(); ++r)
    if (count[r] > 0)
      m.branch_point_centres.emplace_back(static_cast<int>(std::lround(sum[r].x / count[r])),
                                          static_cast<int>(std::lround(sum[r].y / count[r])));
  m.branch_points = static_cast<int>(m.branch_point_centres.size());
  return m;
}

}  // namespace rootdem::analysis
