#include "analysis/mask_holes.hpp"

#include <opencv2/imgproc.hpp>
#include <vector>

namespace rootdem::analysis {

void fill_holes(cv::Mat& mask, double max_area_px) {
  // Two-level contours: outer boundaries and, as their children, the boundaries of holes.
  // Contours see the image as surrounded by background, so a pocket open to the border is no hole.
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  for (std::size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] < 0) continue;  // an outer boundary
    if (max_area_px >= 0 && cv::contourArea(contours[i]) > max_area_px) continue;
    cv::drawContours(mask, contours, static_cast<int>(i), cv::Scalar(255), cv::FILLED);
  }
}

cv::Mat fill_solid_holes(const cv::Mat& mask, const cv::Mat& feature, double max_area) {
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  std::vector<int> holes;
  for (std::size_t i = 0; i < contours.size(); ++i)
    if (hierarchy[i][3] >= 0 && cv::contourArea(contours[i]) <= max_area) holes.push_back(static_cast<int>(i));
  if (holes.empty()) return mask;
  const double fg = cv::mean(feature, mask)[0];
  const double bg = cv::mean(feature, mask == 0)[0];
  cv::Mat filled = mask.clone();
  for (int i : holes) {
    const cv::Rect box = cv::boundingRect(contours[static_cast<std::size_t>(i)]);
    cv::Mat inside = cv::Mat::zeros(box.size(), CV_8UC1);
    cv::drawContours(inside, contours, i, 255, cv::FILLED, cv::LINE_8, cv::noArray(), 0, -box.tl());
    inside &= mask(box) == 0;
    if (cv::countNonZero(inside) == 0) continue;
    if (cv::mean(feature(box), inside)[0] >= bg + 0.6 * (fg - bg)) filled(box).setTo(255, inside);
  }
  return filled;
}

}  // namespace rootdem::analysis
