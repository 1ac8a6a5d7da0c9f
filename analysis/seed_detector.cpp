#include "analysis/seed_detector.hpp"

#include <algorithm>
#include <climits>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace rootdem::analysis {

double typical_root_radius(const cv::Mat& distance_in) {
  CV_Assert(distance_in.type() == CV_32F);
  // Within the foreground's bounding box (padded by a pixel) only.
  const cv::Rect box = cv::boundingRect(distance_in > 0);
  if (box.area() == 0) return 0.0;
  const cv::Rect padded = (box + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect(0, 0, distance_in.cols, distance_in.rows);
  const cv::Mat distance = distance_in(padded);
  cv::Mat grown;
  cv::dilate(distance, grown, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  std::vector<float> ridge;
  for (int y = 0; y < distance.rows; ++y) {
    const float* d = distance.ptr<float>(y);
    const float* g = grown.ptr<float>(y);
    for (int x = 0; x < distance.cols; ++x)
      if (d[x] > 0 && d[x] >= g[x]) ridge.push_back(d[x]);
  }
  if (ridge.empty()) return 0.0;
  auto mid = ridge.begin() + static_cast<std::ptrdiff_t>(ridge.size() / 2);
  std::nth_element(ridge.begin(), mid, ridge.end());
  return *mid;
}

cv::Mat find_seeds(const cv::Mat& mask, const cv::Mat& distance, double typical_radius_px, const SeedOptions& o,
                   int* count) {
  cv::Mat seeds = cv::Mat::zeros(mask.size(), CV_8UC1);
  if (count) *count = 0;
  const double radius = std::max(o.min_radius_px, o.thickness_ratio * typical_radius_px);
  const cv::Mat core = distance >= radius;
  if (cv::countNonZero(core) == 0) return seeds;
  // The thick parts: every disc of that radius that fits inside the mask (an opening).
  const int k = 2 * static_cast<int>(std::ceil(radius)) + 1;
  // Only around the cores: a large elliptic dilation of the whole image would cost more than the
  // rest of the segmentation.
  const cv::Rect around = cv::Rect(cv::boundingRect(core)) + cv::Size(k, k) - cv::Point(k / 2, k / 2);
  const cv::Rect roi = around & cv::Rect(0, 0, mask.cols, mask.rows);
  cv::Mat thick = cv::Mat::zeros(mask.size(), CV_8UC1);
  cv::dilate(core(roi), thick(roi), cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}), {-1, -1}, 1,
             cv::BORDER_CONSTANT, 0);
  thick &= mask;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(thick, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  int found = 0;
  cv::Mat visited;  // a copy of the mask that flood fills mark, made when first needed
  for (const auto& c : contours) {
    if (c.size() < 5) continue;
    const double area = cv::contourArea(c);
    std::vector<cv::Point> hull;
    cv::convexHull(c, hull);
    const double hull_area = cv::contourArea(hull);
    if (hull_area <= 0 || area / hull_area < o.min_solidity) continue;
    const cv::RotatedRect e = cv::fitEllipse(c);
    const double a = std::max(e.size.width, e.size.height), b = std::min(e.size.width, e.size.height);
    if (b <= 0 || a / b > o.max_aspect) continue;
    const cv::Rect box = cv::boundingRect(c) + cv::Size(12, 12) - cv::Point(6, 6);
    const cv::Rect inside = box & cv::Rect(0, 0, mask.cols, mask.rows);
    cv::Mat blob = cv::Mat::zeros(inside.size(), CV_8UC1);
    cv::drawContours(blob, std::vector<std::vector<cv::Point>>{c}, -1, 255, cv::FILLED, cv::LINE_8, cv::noArray(), INT_MAX,
                     -inside.tl());
    cv::Mat near, far;
    cv::dilate(blob, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
    cv::dilate(blob, far, cv::getStructuringElement(cv::MORPH_ELLIPSE, {11, 11}));
    const cv::Mat ring = far & ~near;
    const double ring_px = cv::countNonZero(ring);
    if (ring_px > 0 && cv::countNonZero(ring & mask(inside)) > o.max_contact * ring_px) continue;
    double blob_radius = 0, neck_radius = 0;
    cv::minMaxLoc(distance(inside), nullptr, &blob_radius, nullptr, nullptr, blob);
    cv::minMaxLoc(distance(inside), nullptr, &neck_radius, nullptr, nullptr, ring);
    if (neck_radius > o.max_neck_ratio * blob_radius) continue;
    // The top of the mask the blob belongs to (its part of the mask, flood-filled once).
    if (visited.empty()) visited = mask.clone();
    cv::Rect part;
    const cv::Point start = c.front();
    if (visited.at<unsigned char>(start) == 255) {
      cv::floodFill(visited, start, 128, &part, 0, 0, 8);
    } else {
      cv::floodFill(visited, start, 127, &part, 0, 0, 8);  // already filled: refill to get its box
      cv::floodFill(visited, start, 128, &part, 0, 0, 8);
    }
    const int blob_top = cv::boundingRect(c).y;
    if (part.y < blob_top - o.max_rise_radii * blob_radius) continue;
    seeds(inside) |= blob;
    ++found;
  }
  cv::dilate(seeds, seeds, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  seeds &= mask;
  if (count) *count = found;
  return seeds;
}

}  // namespace rootdem::analysis
