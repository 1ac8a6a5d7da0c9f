#include "analysis/solid_objects.hpp"

#include "analysis/components.hpp"
#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "analysis/mask_holes.hpp"

namespace rootdem::analysis {

namespace {

// Grey level at quantile q (0..1) of an 8-bit image.
int quantile_u8(const cv::Mat& grey, double q) {
  cv::Mat hist;
  const int channels[] = {0};
  const int bins[] = {256};
  const float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::calcHist(&grey, 1, channels, cv::Mat(), hist, 1, bins, ranges);
  const double target = q * static_cast<double>(grey.total());
  double seen = 0;
  for (int v = 0; v < 256; ++v) {
    seen += hist.at<float>(v);
    if (seen >= target) return v;
  }
  return 255;
}

void search(const cv::Mat& binary, bool bright, const DiscMarkerOptions& d, const LabelOptions& l, SolidObjects& out) {
  cv::Mat labels, stats, centroids;
  const int n = components_with_stats(binary, labels, stats, centroids);
  const double min_side = std::min(d.min_diameter_px / 2, l.min_side_px / 2);
  const double max_side = std::max(1.1 * d.max_diameter_fraction * std::min(binary.cols, binary.rows),
                                   l.max_side_fraction * std::max(binary.cols, binary.rows));
  for (int i = 1; i < n; ++i) {
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    if (std::min(box.width, box.height) < min_side || std::max(box.width, box.height) > max_side) continue;
    if (stats.at<int>(i, cv::CC_STAT_AREA) < min_side * min_side) continue;
    if (stats.at<int>(i, cv::CC_STAT_AREA) > l.max_area_fraction * static_cast<double>(binary.total())) continue;
    const cv::Rect padded = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2) & cv::Rect(0, 0, binary.cols, binary.rows);
    cv::Mat object = labels(padded) == i;
    fill_holes(object, -1);
    DiscMarker disc;
    cv::Mat pixels;
    if (as_disc(object, padded.tl(), binary.size(), d, disc, pixels)) {
      disc.bright = bright;
      out.discs.push_back(disc);
      out.objects.push_back({true, padded, pixels});
    } else if (is_label(object, l)) {
      ++out.labels;
      out.objects.push_back({false, padded, object});
    }
  }
}

}  // namespace

SolidObjects find_solid_objects(const cv::Mat& grey_in, const DiscMarkerOptions& disc_options, const LabelOptions& label_options) {
  CV_Assert(grey_in.type() == CV_8UC1);
  const bool halve = std::min(grey_in.cols, grey_in.rows) >= 1024;
  cv::Mat grey;
  DiscMarkerOptions d = disc_options;
  LabelOptions l = label_options;
  if (halve) {
    cv::resize(grey_in, grey, cv::Size((grey_in.cols + 1) / 2, (grey_in.rows + 1) / 2), 0, 0, cv::INTER_AREA);
    d.min_diameter_px /= 2;
    l.min_side_px /= 2;
  } else {
    grey = grey_in;
  }
  SolidObjects out;
  const int background = quantile_u8(grey, 0.5);
  const int hi = quantile_u8(grey, 0.998), lo = quantile_u8(grey, 0.002);
  // A marker or tag is a different material: far brighter or darker than the substrate.
  constexpr int kMinContrast = 40;
  if (hi - background >= kMinContrast) search(grey > (background + hi) / 2, true, d, l, out);
  if (background - lo >= kMinContrast) search(grey < (background + lo) / 2, false, d, l, out);
  // Back to full size, and grown there: anti-aliased rims and shadows go with the objects.
  const cv::Rect image(0, 0, grey_in.cols, grey_in.rows);
  for (SolidObject& obj : out.objects) {
    cv::Mat pixels = obj.pixels;
    cv::Rect box = obj.box;
    if (halve) {
      box = cv::Rect(2 * box.x, 2 * box.y, 2 * box.width, 2 * box.height) & image;
      cv::resize(obj.pixels, pixels, box.size(), 0, 0, cv::INTER_NEAREST);
    }
    const int grow = obj.disc ? 2 : 3;
    const cv::Rect grown = cv::Rect(box.x - grow, box.y - grow, box.width + 2 * grow, box.height + 2 * grow) & image;
    cv::Mat canvas = cv::Mat::zeros(grown.size(), CV_8UC1);
    pixels.copyTo(canvas(cv::Rect(box.tl() - grown.tl(), box.size())));
    cv::dilate(canvas, canvas, cv::getStructuringElement(obj.disc ? cv::MORPH_ELLIPSE : cv::MORPH_RECT, {2 * grow + 1, 2 * grow + 1}));
    obj.box = grown;
    obj.pixels = canvas;
  }
  if (halve)
    for (DiscMarker& m : out.discs) {
      m.centre = m.centre * 2.0 + cv::Point2d(0.5, 0.5);
      m.diameter_px *= 2;
    }
  out.disc_region = solid_region_within(out, true, {}, grey_in.size());
  out.label_region = solid_region_within(out, false, {}, grey_in.size());
  std::sort(out.discs.begin(), out.discs.end(), [](const DiscMarker& a, const DiscMarker& b) {
    if (a.cut_by_border != b.cut_by_border) return !a.cut_by_border;
    return a.diameter_px > b.diameter_px;
  });
  return out;
}

cv::Mat solid_region_within(const SolidObjects& objects, bool discs, const cv::Mat& where, cv::Size size) {
  cv::Mat region = cv::Mat::zeros(size, CV_8UC1);
  for (const SolidObject& obj : objects.objects) {
    if (obj.disc != discs) continue;
    if (!where.empty()) {
      const double all = cv::countNonZero(obj.pixels);
      if (cv::countNonZero(obj.pixels & where(obj.box)) <= 0.5 * all) continue;
    }
    region(obj.box) |= obj.pixels;
  }
  return region;
}

}  // namespace rootdem::analysis
