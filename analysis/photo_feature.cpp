#include "analysis/photo_feature.hpp"

#include "analysis/mask_holes.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace rootdem::analysis {

namespace {

// Median of an 8-bit channel from its histogram.
int median_u8(const cv::Mat& channel) {
  std::array<long, 256> hist{};
  for (int y = 0; y < channel.rows; ++y) {
    const auto* row = channel.ptr<unsigned char>(y);
    for (int x = 0; x < channel.cols; ++x) ++hist[row[x]];
  }
  const long half = static_cast<long>(channel.total()) / 2;
  long seen = 0;
  for (int v = 0; v < 256; ++v) {
    seen += hist[static_cast<std::size_t>(v)];
    if (seen > half) return v;
  }
  return 255;
}

struct MedianColour {
  int b = 0, g = 0, r = 0;
  double saturation() const {
    const int hi = std::max({b, g, r}), lo = std::min({b, g, r});
    return hi > 0 ? static_cast<double>(hi - lo) / hi : 0.0;
  }
  int brightest() const { return std::max({b, g, r}); }
};

MedianColour median_colour(const cv::Mat& image) {
  cv::Mat small;
  // A subsample is plenty for a median colour.
  const double scale = std::min(1.0, 256.0 / std::max(image.cols, image.rows));
  // Nearest-neighbour sampling: the median of a quarter of a million samples needs no averaging.
  cv::resize(image, small, cv::Size(), scale, scale, cv::INTER_NEAREST);
  std::array<cv::Mat, 3> bgr;
  cv::split(small, bgr.data());
  return {median_u8(bgr[0]), median_u8(bgr[1]), median_u8(bgr[2])};
}

}  // namespace

double background_saturation(const cv::Mat& image) {
  if (image.channels() != 3) return 0.0;
  return median_colour(image).saturation();
}

cv::Mat root_feature(const cv::Mat& image, bool colour_cue, const cv::Mat& grey_in) {
  if (image.channels() == 1) return image;
  cv::Mat grey = grey_in;
  if (grey.empty()) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  if (!colour_cue) return grey;
  // (1 - S) with S = (max - min) / max is min / max, so the feature is grey * min / max, rounded:
  // (g lo + hi / 2) / hi, by multiplication with ceil(2^32 / hi), which is exact for numerators
  // below 2^24 (divisions would keep the loop from being vectorised).
  static const std::array<std::uint64_t, 256> reciprocal = [] {
    std::array<std::uint64_t, 256> r{};
    for (std::uint64_t d = 1; d < 256; ++d) r[d] = ((std::uint64_t{1} << 32) + d - 1) / d;
    return r;
  }();
  cv::Mat feature(image.size(), CV_8UC1);
  for (int y = 0; y < image.rows; ++y) {
    const auto* px = image.ptr<cv::Vec3b>(y);
    const auto* g = grey.ptr<unsigned char>(y);
    auto* out = feature.ptr<unsigned char>(y);
    for (int x = 0; x < image.cols; ++x) {
      const unsigned lo = std::min({px[x][0], px[x][1], px[x][2]});
      const unsigned hi = std::max({px[x][0], px[x][1], px[x][2]});
      const std::uint64_t n = g[x] * lo + hi / 2;
      out[x] = static_cast<unsigned char>(hi > 0 ? (n * reciprocal[hi]) >> 32 : 0);
    }
  }
  return feature;
}

cv::Mat coloured_substrate(const cv::Mat& image, double max_root_width_px) {
  if (image.channels() != 3) return cv::Mat(image.size(), CV_8UC1, cv::Scalar(255));
  // The paper is a large region: judging it on a half-size image costs a quarter and moves its
  // edge by at most a pixel, which the margin below absorbs.
  const bool halve = std::min(image.cols, image.rows) >= 512;
  cv::Mat work;
  if (halve) {
    cv::resize(image, work, cv::Size((image.cols + 1) / 2, (image.rows + 1) / 2), 0, 0, cv::INTER_NEAREST);
  } else {
    work = image;
  }
  // Dark pixels have meaningless saturation (a few grey levels of noise), so the substrate must
  // also be at least half as bright as the median colour.
  const MedianColour paper = median_colour(image);
  const double half = 0.5 * paper.saturation();
  const int dim = paper.brightest() / 2;
  cv::Mat mask(work.size(), CV_8UC1);
  for (int y = 0; y < work.rows; ++y) {
    const auto* px = work.ptr<cv::Vec3b>(y);
    auto* out = mask.ptr<unsigned char>(y);
    for (int x = 0; x < work.cols; ++x) {
      const int lo = std::min({px[x][0], px[x][1], px[x][2]});
      const int hi = std::max({px[x][0], px[x][1], px[x][2]});
      out[x] = hi > dim && (hi - lo) >= half * hi ? 255 : 0;
    }
  }
  cv::medianBlur(mask, mask, 5);
  const double root_width = halve ? max_root_width_px / 2 : max_root_width_px;
  const int close = 2 * static_cast<int>(std::lround(root_width)) + 1;
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {close, close}), {-1, -1}, 1,
                   cv::BORDER_REPLICATE);
  // Seeds, debris and root crowns lying on the paper are still on the paper.
  fill_holes(mask, -1);
  if (halve) {
    cv::Mat full;
    cv::resize(mask, full, image.size(), 0, 0, cv::INTER_NEAREST);
    mask = full;
  }
  cv::erode(mask, mask, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
  return mask;
}

cv::Mat grey_substrate(const cv::Mat& feature, double max_root_width_px) {
  const cv::Mat everything(feature.size(), CV_8UC1, cv::Scalar(255));
  if (feature.cols < 16 || feature.rows < 16) return everything;
  const bool halve = std::min(feature.cols, feature.rows) >= 512;
  cv::Mat work;
  if (halve) {
    cv::resize(feature, work, cv::Size((feature.cols + 1) / 2, (feature.rows + 1) / 2), 0, 0, cv::INTER_NEAREST);
  } else {
    work = feature.clone();
  }
  cv::medianBlur(work, work, 5);
  // Two classes by Otsu's threshold; the substrate is in the class of the median pixel.
  cv::Mat upper;
  const double t = cv::threshold(work, upper, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  const int median = median_u8(work);
  cv::Mat same = median > t ? upper : (upper == 0);
  const cv::Scalar mean_same = cv::mean(work, same), mean_other = cv::mean(work, same == 0);
  // A frame is a different material: far darker or brighter than the substrate.
  constexpr double kMinContrast = 40.0;
  if (std::abs(mean_same[0] - mean_other[0]) < kMinContrast) return everything;
  const double root_width = halve ? max_root_width_px / 2 : max_root_width_px;
  const int close = 2 * static_cast<int>(std::lround(root_width)) + 1;
  cv::morphologyEx(same, same, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {close, close}), {-1, -1}, 1,
                   cv::BORDER_REPLICATE);
  // Only the areas are needed: OpenCV 4.6's 4-connected labelling takes five times longer with
  // its statistics than without, so the areas are counted here.
  cv::Mat labels;
  const int n = cv::connectedComponents(same, labels, 4, CV_32S);
  std::vector<int> area(static_cast<std::size_t>(n), 0);
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    for (int x = 0; x < labels.cols; ++x) ++area[static_cast<std::size_t>(l[x])];
  }
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (best == 0 || area[static_cast<std::size_t>(i)] > area[static_cast<std::size_t>(best)]) best = i;
  if (best == 0) return everything;
  cv::Mat mask = labels == best;
  // Roots, seeds, labels and specks lying on the substrate are on it.
  fill_holes(mask, -1);
  const double share = cv::countNonZero(mask) / static_cast<double>(mask.total());
  if (share > 0.97 || share < 0.2) return everything;
  if (halve) {
    cv::Mat full;
    cv::resize(mask, full, feature.size(), 0, 0, cv::INTER_NEAREST);
    mask = full;
  }
  cv::erode(mask, mask, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
  return mask;
}

}  // namespace rootdem::analysis
