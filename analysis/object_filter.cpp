#include "analysis/object_filter.hpp"

#include "analysis/components.hpp"
#include "analysis/label_detector.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace rootdem::analysis {

ObjectFilterResult filter_root_objects(const cv::Mat& input, const ObjectFilterOptions& o, const cv::Mat& edges) {
  ObjectFilterResult r;
  cv::Mat mask;
  cv::morphologyEx(input, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}), {-1, -1}, 1,
                   cv::BORDER_CONSTANT, 0);
  // One contour pass: holes (children) up to the size limit are filled, and outer boundaries
  // (filling holes leaves them as they are) give each object's perimeter and the area it
  // encloses (a ring - the rim of a bright disc or a label seen by the line filter - encloses far
  // more than its own pixels). Compressed contours have the same length and area.
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  for (std::size_t i = 0; i < contours.size(); ++i)
    if (hierarchy[i][3] >= 0 && (o.max_hole_area_px < 0 || cv::contourArea(contours[i]) <= o.max_hole_area_px))
      cv::drawContours(mask, contours, static_cast<int>(i), cv::Scalar(255), cv::FILLED);

  cv::Mat labels, stats, centroids;
  const int n = components_with_stats(mask, labels, stats, centroids);
  std::vector<double> perimeter(static_cast<std::size_t>(n), 0.0), enclosed(static_cast<std::size_t>(n), 0.0);
  for (std::size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] >= 0) continue;
    const auto label = static_cast<std::size_t>(labels.at<int>(contours[i].front()));
    const double length = cv::arcLength(contours[i], true);
    if (length > perimeter[label]) {
      perimeter[label] = length;
      enclosed[label] = cv::contourArea(contours[i]);
    }
  }
  // The edge bands: 3 px inside the image border, and around the given edges.
  cv::Mat band(mask.size(), CV_8UC1, cv::Scalar(255));
  if (mask.cols > 6 && mask.rows > 6) band(cv::Rect(3, 3, mask.cols - 6, mask.rows - 6)).setTo(0);
  cv::Mat near_edge;
  if (!edges.empty()) cv::dilate(edges, near_edge, cv::getStructuringElement(cv::MORPH_RECT, {7, 7}));
  std::vector<long> border_contact(static_cast<std::size_t>(n), 0), edge_contact(static_cast<std::size_t>(n), 0);
  for (int y = 0; y < mask.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    const auto* b = band.ptr<unsigned char>(y);
    const auto* e = near_edge.empty() ? nullptr : near_edge.ptr<unsigned char>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (!l[x]) continue;
      if (b[x]) ++border_contact[static_cast<std::size_t>(l[x])];
      if (e && e[x]) ++edge_contact[static_cast<std::size_t>(l[x])];
    }
  }

  std::vector<unsigned char> keep(static_cast<std::size_t>(n), 0);
  std::vector<RemovalReason> why(static_cast<std::size_t>(n), RemovalReason::kept);
  for (int i = 1; i < n; ++i) {
    const double area = stats.at<int>(i, cv::CC_STAT_AREA);
    const double p = perimeter[static_cast<std::size_t>(i)];
    const double long_side = std::max(stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    const auto k = static_cast<std::size_t>(i);
    if (area < o.min_area_px) {
      ++r.removed_small;
      why[k] = RemovalReason::speck;
    } else if (p * p / (4.0 * std::max(area, enclosed[k])) < o.min_elongation) {
      ++r.removed_shape;
      why[k] = RemovalReason::compact;
    } else if (o.remove_border_objects && static_cast<double>(border_contact[k] + edge_contact[k]) > 0.5 * long_side) {
      ++r.removed_border;
      why[k] = border_contact[k] >= edge_contact[k] ? RemovalReason::border : RemovalReason::frame;
    } else {
      keep[static_cast<std::size_t>(i)] = 1;
      ++r.kept;
    }
  }
  double largest = 0;
  for (int i = 1; i < n; ++i)
    if (keep[static_cast<std::size_t>(i)]) largest = std::max(largest, static_cast<double>(stats.at<int>(i, cv::CC_STAT_AREA)));
  for (int i = 1; i < n; ++i) {
    if (keep[static_cast<std::size_t>(i)] && stats.at<int>(i, cv::CC_STAT_AREA) < o.min_relative_area * largest) {
      keep[static_cast<std::size_t>(i)] = 0;
      why[static_cast<std::size_t>(i)] = RemovalReason::debris;
      --r.kept;
      ++r.removed_small;
    }
  }
  if (o.max_letter_height_px > 0) {
    std::vector<cv::Rect> boxes;
    std::vector<int> which;
    // Letters are small, and some ("o", "0") are rings: every object is a candidate, whatever the
    // rules above made of it, and a line of writing is dropped as a label as a whole.
    for (int i = 1; i < n; ++i) {
      boxes.emplace_back(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                         stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
      which.push_back(i);
    }
    const std::vector<bool> writing = writing_marks(boxes, o.max_letter_height_px);
    for (std::size_t k = 0; k < which.size(); ++k) {
      const auto i = static_cast<std::size_t>(which[k]);
      if (!writing[k]) continue;
      if (keep[i]) --r.kept;
      keep[i] = 0;
      why[i] = RemovalReason::label;
    }
  }
  r.mask = cv::Mat::zeros(mask.size(), CV_8UC1);
  r.reasons = cv::Mat::zeros(mask.size(), CV_8UC1);
  for (int y = 0; y < mask.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    auto* m = r.mask.ptr<unsigned char>(y);
    auto* w = r.reasons.ptr<unsigned char>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (!l[x]) continue;
      if (keep[static_cast<std::size_t>(l[x])]) {
        m[x] = 255;
      } else {
        w[x] = static_cast<unsigned char>(why[static_cast<std::size_t>(l[x])]);
      }
    }
  }
  return r;
}

}  // namespace rootdem::analysis
