#include "analysis/label_detector.hpp"

#include "analysis/components.hpp"
#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "analysis/solid_objects.hpp"

namespace rootdem::analysis {

bool is_label(const cv::Mat& object, const LabelOptions& o) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(object, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  if (contours.empty()) return false;
  const auto& outline = *std::max_element(contours.begin(), contours.end(),
                                          [](const auto& a, const auto& b) { return cv::contourArea(a) < cv::contourArea(b); });
  const cv::RotatedRect rect = cv::minAreaRect(outline);
  if (std::min(rect.size.width, rect.size.height) + 1 < o.min_side_px) return false;
  const double rect_area = static_cast<double>(rect.size.width + 1) * static_cast<double>(rect.size.height + 1);
  return cv::countNonZero(object) >= o.min_rectangularity * rect_area;
}

cv::Mat find_labels(const cv::Mat& grey, const LabelOptions& o, int* count) {
  SolidObjects found = find_solid_objects(grey, DiscMarkerOptions{}, o);
  if (count) *count = found.labels;
  return found.label_region;
}

std::vector<bool> writing_marks(const std::vector<cv::Rect>& boxes, double max_letter_height_px, int min_letters,
                                int* lines_found) {
  struct Mark {
    std::size_t index;
    cv::Rect box;
    double cy;
  };
  std::vector<Mark> marks;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const cv::Rect& box = boxes[i];
    if (box.height < 3 || box.height > max_letter_height_px || box.width > 6 * box.height) continue;
    marks.push_back({i, box, box.y + 0.5 * box.height});
  }
  std::sort(marks.begin(), marks.end(), [](const Mark& a, const Mark& b) { return a.box.x < b.box.x; });
  std::vector<int> parent(marks.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i)
      i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  };
  for (std::size_t i = 0; i < marks.size(); ++i) {
    for (std::size_t j = i + 1; j < marks.size(); ++j) {
      const Mark& a = marks[i];
      const Mark& b = marks[j];
      const double h = std::max(a.box.height, b.box.height);
      const double gap = b.box.x - (a.box.x + a.box.width);
      if (gap > 1.5 * max_letter_height_px) break;  // sorted by x: later marks are further right
      if (gap > 1.5 * h || gap < -0.3 * h) continue;
      if (std::abs(a.cy - b.cy) > 0.35 * h) continue;
      const double ratio = h / std::min(a.box.height, b.box.height);
      if (ratio > 2.5) continue;
      parent[static_cast<std::size_t>(find(static_cast<int>(j)))] = find(static_cast<int>(i));
    }
  }
  std::vector<int> members(marks.size(), 0);
  for (std::size_t i = 0; i < marks.size(); ++i) ++members[static_cast<std::size_t>(find(static_cast<int>(i)))];
  std::vector<bool> writing(boxes.size(), false);
  int lines = 0;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const int root = find(static_cast<int>(i));
    if (members[static_cast<std::size_t>(root)] >= min_letters) {
      writing[marks[i].index] = true;
      if (root == static_cast<int>(i)) ++lines;
    }
  }
  if (lines_found) *lines_found = lines;
  return writing;
}

cv::Mat find_handwriting(const cv::Mat& mask, double max_letter_height_px, int min_letters, int* lines_found) {
  cv::Mat labels, stats, centroids;
  const int n = components_with_stats(mask != 0, labels, stats, centroids);
  std::vector<cv::Rect> boxes;
  for (int i = 1; i < n; ++i)
    boxes.emplace_back(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP), stats.at<int>(i, cv::CC_STAT_WIDTH),
                       stats.at<int>(i, cv::CC_STAT_HEIGHT));
  const std::vector<bool> writing = writing_marks(boxes, max_letter_height_px, min_letters, lines_found);
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8UC1);
  for (int y = 0; y < mask.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    auto* o = out.ptr<unsigned char>(y);
    for (int x = 0; x < mask.cols; ++x)
      if (l[x] && writing[static_cast<std::size_t>(l[x] - 1)]) o[x] = 255;
  }
  return out;
}

}  // namespace rootdem::analysis
