#include "analysis/green_tissue.hpp"

#include "analysis/components.hpp"
#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace rootdem::analysis {

namespace {

cv::Mat green_pixels(const cv::Mat& image, const GreenTissueOptions& o);

}  // namespace

cv::Mat find_green_tissue(const cv::Mat& image, const GreenTissueOptions& options) {
  if (image.channels() != 3) return cv::Mat::zeros(image.size(), CV_8UC1);
  // Shoots are large: judged on a half-size image at a quarter of the cost, after a look at every
  // fourth pixel of every fourth row finds any green at all.
  cv::Mat sample;
  cv::resize(image, sample, cv::Size(), 0.25, 0.25, cv::INTER_NEAREST);
  if (cv::countNonZero(green_pixels(sample, {options.min_hue_deg, options.max_hue_deg, options.min_saturation,
                                             options.min_value, 0.0})) == 0)
    return cv::Mat::zeros(image.size(), CV_8UC1);
  const bool halve = std::min(image.cols, image.rows) >= 512;
  cv::Mat work = image;
  GreenTissueOptions o = options;
  if (halve) {
    cv::resize(image, work, cv::Size((image.cols + 1) / 2, (image.rows + 1) / 2), 0, 0, cv::INTER_AREA);
    o.min_area_px /= 4;
  }
  cv::Mat green = green_pixels(work, o);
  cv::dilate(green, green, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  if (halve) {
    cv::Mat full;
    cv::resize(green, full, image.size(), 0, 0, cv::INTER_NEAREST);
    green = full;
  }
  return green;
}

namespace {

cv::Mat green_pixels(const cv::Mat& image, const GreenTissueOptions& o) {
  cv::Mat green = cv::Mat::zeros(image.size(), CV_8UC1);
  const double min_s = o.min_saturation, min_v = o.min_value * 255.0;
  for (int y = 0; y < image.rows; ++y) {
    const auto* px = image.ptr<cv::Vec3b>(y);
    auto* out = green.ptr<unsigned char>(y);
    for (int x = 0; x < image.cols; ++x) {
      const int b = px[x][0], g = px[x][1], r = px[x][2];
      const int hi = std::max({b, g, r}), lo = std::min({b, g, r});
      // Blue-dominant pixels are never green tissue (hues of 180-300 deg).
      if (hi < min_v || b == hi || hi == lo) continue;
      if (static_cast<double>(hi - lo) / hi < min_s) continue;
      const double span = hi - lo;
      const double hue = g == hi ? 60.0 * (2.0 + (b - r) / span) : 60.0 * ((g - b) / span);
      out[x] = hue >= o.min_hue_deg && hue <= o.max_hue_deg ? 255 : 0;
    }
  }
  if (o.min_area_px <= 0) return green;
  cv::morphologyEx(green, green, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  cv::Mat labels, stats, centroids;
  const int n = components_with_stats(green, labels, stats, centroids);
  for (int y = 0; y < green.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    auto* g = green.ptr<unsigned char>(y);
    for (int x = 0; x < green.cols; ++x)
      if (l[x] && stats.at<int>(l[x], cv::CC_STAT_AREA) < o.min_area_px) g[x] = 0;
  }
  (void)n;
  return green;
}

}  // namespace

}  // namespace rootdem::analysis
