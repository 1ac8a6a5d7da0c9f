#include "analysis/polarity.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>
#include <opencv2/imgproc.hpp>

#include "analysis/illumination.hpp"
#include "analysis/line_filter.hpp"

namespace rootdem::analysis {

namespace {

long count_above(const cv::Mat& image, float t) {
  long n = 0;
  for (int y = 0; y < image.rows; ++y) {
    const float* row = image.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) n += row[x] > t;
  }
  return n;
}

// A high quantile of the line strength: the root's centre line, not a single speck. The value at
// rank floor(q (n - 1)) of the sorted sample, found as the smallest of the n - rank largest values
// kept in a heap: one pass, no copy of the sample (nth_element on it cost several ms per call).
float high_quantile(const cv::Mat& image, double q) {
  // Every other row: the quantile of a million pixels does not need all of them.
  const std::size_t n = static_cast<std::size_t>((image.rows + 1) / 2) * static_cast<std::size_t>(image.cols);
  if (n == 0) return 0.0f;
  const auto rank = static_cast<std::size_t>(q * static_cast<double>(n - 1));
  const std::size_t keep = n - rank;
  std::vector<float> top;  // min-heap of the `keep` largest values seen
  top.reserve(keep);
  for (int y = 0; y < image.rows; y += 2) {
    const float* row = image.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) {
      if (top.size() < keep) {
        top.push_back(row[x]);
        std::push_heap(top.begin(), top.end(), std::greater<>());
      } else if (row[x] > top.front()) {
        std::pop_heap(top.begin(), top.end(), std::greater<>());
        top.back() = row[x];
        std::push_heap(top.begin(), top.end(), std::greater<>());
      }
    }
  }
  return top.front();
}

}  // namespace

Polarity detect_polarity(const cv::Mat& grey, double root_width_px, double k) {
  if (grey.empty()) return Polarity::light;
  // Half size is plenty to see which way the roots go and quarters the cost.
  const bool halve = std::min(grey.cols, grey.rows) >= 512;
  cv::Mat small;
  if (halve) {
    cv::resize(grey, small, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  } else {
    small = grey;
  }
  cv::Mat f;
  small.convertTo(f, CV_32F);
  // One scale, that of a typical root, is enough to tell the sides apart.
  const std::vector<double> all = line_scales_for_width(halve ? std::max(2.0, root_width_px / 2) : root_width_px);
  const std::vector<double> scales{all[all.size() / 2]};
  const cv::Mat light = bright_line_strength(f, scales);
  const cv::Mat dark = bright_line_strength(255.0f - f, scales);
  // The flanks of a bright root look like two faint dark lines beside it, so counting pixels above
  // a noise threshold can favour the wrong side; pixels above half the strongest lines' strength
  // belong to the centre lines only.
  const NoiseLevel noise = noise_level(light);
  const float strongest = std::max(high_quantile(light, 0.9999), high_quantile(dark, 0.9999));
  const float floor = static_cast<float>(noise.median + k * std::max(noise.sigma, 0.5));
  const float t = std::max(floor, 0.5f * strongest);
  const long n_light = count_above(light, t);
  const long n_dark = count_above(dark, t);
  return n_dark > n_light ? Polarity::dark : Polarity::light;
}

}  // namespace rootdem::analysis
