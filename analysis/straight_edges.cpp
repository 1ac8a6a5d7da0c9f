#include "analysis/straight_edges.hpp"

#include "analysis/components.hpp"
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace rootdem::analysis {

namespace {

// Pixels of `mask` on runs of at least `length` along rows (level) or columns (upright), after
// thickening the mask across the runs by `slack` pixels each side: an opening by a straight
// segment, computed from run lengths in one pass (a morphological opening with a long kernel
// costs its length per pixel).
cv::Mat straight_runs(const cv::Mat& mask, int length, int slack, bool level) {
  cv::Mat thick;
  const cv::Size across = level ? cv::Size(1, 2 * slack + 1) : cv::Size(2 * slack + 1, 1);
  cv::dilate(mask, thick, cv::getStructuringElement(cv::MORPH_RECT, across));
  if (!level) thick = thick.t();
  cv::Mat runs = cv::Mat::zeros(thick.size(), CV_8UC1);
  for (int y = 0; y < thick.rows; ++y) {
    const auto* in = thick.ptr<unsigned char>(y);
    auto* out = runs.ptr<unsigned char>(y);
    int x = 0;
    while (x < thick.cols) {
      if (!in[x]) {
        ++x;
        continue;
      }
      const int start = x;
      while (x < thick.cols && in[x]) ++x;
      if (x - start >= length) std::fill(out + start, out + x, static_cast<unsigned char>(255));
    }
  }
  return level ? runs : cv::Mat(runs.t());
}

}  // namespace

cv::Mat find_straight_edges(const cv::Mat& mask, const StraightEdgeOptions& o) {
  CV_Assert(mask.type() == CV_8UC1);
  cv::Mat edges = cv::Mat::zeros(mask.size(), CV_8UC1);
  const int level_length = static_cast<int>(std::lround(o.min_length_fraction * mask.cols));
  const int upright_length = static_cast<int>(std::lround(o.min_length_fraction * mask.rows));
  if (level_length >= 8) edges |= straight_runs(mask, level_length, o.slack_px, true);
  const int margin = std::min(mask.cols, static_cast<int>(std::ceil(o.vertical_margin_fraction * mask.cols)));
  if (upright_length >= 8 && margin > 0) {
    // Only the margins are searched (the slack reaches into them from the columns beside).
    for (const cv::Range cols : {cv::Range(0, margin), cv::Range(mask.cols - margin, mask.cols)}) {
      cv::Mat part = edges.colRange(cols);
      part |= straight_runs(mask.colRange(cols).clone(), upright_length, o.slack_px, false);
    }
  }
  cv::dilate(edges, edges, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  return edges & mask;
}

cv::Mat region_above_surface(const cv::Mat& edges, const cv::Mat& roots) {
  if (edges.empty() || cv::countNonZero(edges) == 0) return {};
  cv::Mat labels, stats, centroids;
  const int n = components_with_stats(edges, labels, stats, centroids);
  int best = 0;
  double best_below = 0;
  std::vector<int> best_top;
  for (int i = 1; i < n; ++i) {
    const int x0 = stats.at<int>(i, cv::CC_STAT_LEFT), w = stats.at<int>(i, cv::CC_STAT_WIDTH);
    if (w < edges.cols / 2 || stats.at<int>(i, cv::CC_STAT_HEIGHT) > edges.rows / 10) continue;
    if (centroids.at<double>(i, 1) > 0.4 * edges.rows) continue;
    // The edge's top, column by column; columns it skips take the nearest known value.
    std::vector<int> top(static_cast<std::size_t>(edges.cols), -1);
    for (int y = stats.at<int>(i, cv::CC_STAT_TOP); y < stats.at<int>(i, cv::CC_STAT_TOP) + stats.at<int>(i, cv::CC_STAT_HEIGHT); ++y) {
      const int* l = labels.ptr<int>(y);
      for (int x = x0; x < x0 + w; ++x)
        if (l[x] == i && top[static_cast<std::size_t>(x)] < 0) top[static_cast<std::size_t>(x)] = y;
    }
    int last = -1;
    for (int x = 0; x < edges.cols; ++x) {
      if (top[static_cast<std::size_t>(x)] >= 0) {
        if (last >= 0)
          for (int k = last + 1; k < x; ++k)
            top[static_cast<std::size_t>(k)] = top[static_cast<std::size_t>(last)] +
                                               (top[static_cast<std::size_t>(x)] - top[static_cast<std::size_t>(last)]) * (k - last) / (x - last);
        last = x;
      }
    }
    const int first = x0;
    for (int x = 0; x < first; ++x) top[static_cast<std::size_t>(x)] = top[static_cast<std::size_t>(first)];
    for (int x = last + 1; x < edges.cols; ++x) top[static_cast<std::size_t>(x)] = top[static_cast<std::size_t>(last)];
    // Roots hanging from it: mask pixels in the band below it, as deep as a tenth of the image.
    const int depth = std::max(4, edges.rows / 10);
    double below = 0;
    for (int x = 0; x < edges.cols; ++x)
      for (int y = top[static_cast<std::size_t>(x)]; y < std::min(edges.rows, top[static_cast<std::size_t>(x)] + depth); ++y)
        below += roots.at<unsigned char>(y, x) != 0;
    if (below > best_below) best = i, best_below = below, best_top = top;
  }
  if (best == 0) return {};
  cv::Mat above = cv::Mat::zeros(edges.size(), CV_8UC1);
  for (int x = 0; x < edges.cols; ++x) above.col(x).rowRange(0, std::max(0, best_top[static_cast<std::size_t>(x)] - 1)).setTo(255);
  return above;
}

}  // namespace rootdem::analysis
