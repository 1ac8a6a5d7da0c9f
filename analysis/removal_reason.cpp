#include "analysis/removal_reason.hpp"

#include <opencv2/imgproc.hpp>

namespace rootdem::analysis {

const char* to_string(RemovalReason r) {
  switch (r) {
    case RemovalReason::kept: return "kept";
    case RemovalReason::speck: return "speck";
    case RemovalReason::debris: return "debris";
    case RemovalReason::compact: return "compact";
    case RemovalReason::border: return "border";
    case RemovalReason::frame: return "frame";
    case RemovalReason::straight_edge: return "straight_edge";
    case RemovalReason::disc_marker: return "disc_marker";
    case RemovalReason::label: return "label";
    case RemovalReason::seed: return "seed";
    case RemovalReason::shoot: return "shoot";
    case RemovalReason::above_surface: return "above_surface";
    case RemovalReason::excluded: return "excluded";
    case RemovalReason::stem: return "stem";
  }
  return "?";
}

cv::Scalar overlay_colour(RemovalReason r) {
  switch (r) {
    case RemovalReason::kept: return {255, 255, 255};
    case RemovalReason::speck: return {160, 160, 160};
    case RemovalReason::debris: return {110, 110, 110};
    case RemovalReason::compact: return {180, 105, 255};     // pink
    case RemovalReason::border: return {0, 0, 255};          // red
    case RemovalReason::frame: return {0, 128, 255};         // orange
    case RemovalReason::straight_edge: return {0, 215, 255}; // gold
    case RemovalReason::disc_marker: return {255, 0, 255};   // magenta
    case RemovalReason::label: return {255, 255, 0};         // cyan
    case RemovalReason::seed: return {19, 69, 139};          // brown
    case RemovalReason::shoot: return {0, 200, 0};           // green
    case RemovalReason::above_surface: return {120, 220, 120}; // pale green
    case RemovalReason::excluded: return {80, 40, 40};       // dark blue-grey
    case RemovalReason::stem: return {0, 140, 110};          // olive
  }
  return {0, 0, 0};
}

void mark_removed(cv::Mat& reasons, const cv::Mat& pixels, RemovalReason why) {
  CV_Assert(reasons.type() == CV_8UC1 && pixels.type() == CV_8UC1 && pixels.size() == reasons.size());
  if (cv::countNonZero(pixels) == 0) return;  // most detectors find nothing: no pass over the image
  const auto code = static_cast<unsigned char>(why);
  for (int y = 0; y < reasons.rows; ++y) {
    const auto* p = pixels.ptr<unsigned char>(y);
    auto* r = reasons.ptr<unsigned char>(y);
    for (int x = 0; x < reasons.cols; ++x)
      if (p[x] && !r[x]) r[x] = code;
  }
}

void merge_removed(cv::Mat& reasons, const cv::Mat& more) {
  CV_Assert(reasons.type() == CV_8UC1 && more.type() == CV_8UC1 && more.size() == reasons.size());
  for (int y = 0; y < reasons.rows; ++y) {
    const auto* m = more.ptr<unsigned char>(y);
    auto* r = reasons.ptr<unsigned char>(y);
    for (int x = 0; x < reasons.cols; ++x)
      if (m[x] && !r[x]) r[x] = m[x];
  }
}

RemovalCounts count_removed_objects(const cv::Mat& reasons) {
  RemovalCounts counts{};
  // Each reason's bounding box in one pass, then its objects within that box.
  std::array<cv::Rect, kRemovalReasons> boxes{};
  std::array<bool, kRemovalReasons> seen{};
  for (int y = 0; y < reasons.rows; ++y) {
    const auto* r = reasons.ptr<unsigned char>(y);
    for (int x = 0; x < reasons.cols; ++x) {
      if (!r[x] || r[x] >= kRemovalReasons) continue;
      cv::Rect& b = boxes[r[x]];
      if (!seen[r[x]]) {
        b = cv::Rect(x, y, 1, 1);
        seen[r[x]] = true;
      } else {
        b |= cv::Rect(x, y, 1, 1);
      }
    }
  }
  for (int r = 1; r < kRemovalReasons; ++r) {
    if (!seen[static_cast<std::size_t>(r)]) continue;
    const cv::Rect b = boxes[static_cast<std::size_t>(r)];
    cv::Mat labels;
    counts[static_cast<std::size_t>(r)] = cv::connectedComponents(reasons(b) == r, labels, 8, CV_32S) - 1;
  }
  return counts;
}

}  // namespace rootdem::analysis
