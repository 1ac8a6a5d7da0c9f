#include "analysis/root_traits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "analysis/pixel_neighbours.hpp"
#include "analysis/sample_median.hpp"
#include "analysis/skeleton_metrics.hpp"

namespace rootdem::analysis {

namespace {

std::vector<LengthBin> bins_from_bounds(const std::vector<double>& bounds_px) {
  std::vector<LengthBin> bins;
  double low = 0;
  for (double b : bounds_px) {
    bins.push_back({low, b, 0.0});
    low = b;
  }
  bins.push_back({low, std::numeric_limits<double>::infinity(), 0.0});
  return bins;
}

}  // namespace

RootTraits measure_traits(const cv::Mat& mask, const cv::Mat& skeleton, const cv::Mat& distance, const SkeletonMetrics& sm,
                          const RootArchitecture& arch, double total_length_px, const TraitOptions& o,
                          const std::optional<double>& px_per_mm, const BoxDimensionOptions& box) {
  RootTraits t;
  t.total_length_px = total_length_px;
  t.network_area_px = cv::countNonZero(mask);
  const double scale = px_per_mm.value_or(1.0);
  std::vector<double> bounds;
  for (double b : px_per_mm ? o.diameter_classes_mm : o.diameter_classes_px) bounds.push_back(b * scale);
  t.length_by_diameter = bins_from_bounds(bounds);
  const double bin = px_per_mm ? o.depth_bin_mm * scale : o.depth_bin_px;

  if (t.network_area_px > 0) {
    const cv::Rect box_px = cv::boundingRect(mask);
    t.depth_px = box_px.height;
    t.max_width_px = box_px.width;
    t.width_to_depth = t.max_width_px / t.depth_px;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask.clone(), contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
    std::vector<cv::Point> all;
    for (const auto& c : contours) {
      t.perimeter_px += c.size() > 1 ? cv::arcLength(c, true) : 0.0;
      all.insert(all.end(), c.begin(), c.end());
    }
    std::vector<cv::Point> hull;
    cv::convexHull(all, hull);
    t.convex_area_px = cv::contourArea(hull);
    t.solidity = t.convex_area_px > 0 ? std::min(1.0, t.network_area_px / t.convex_area_px) : 1.0;
    // Roots crossing each row: background-to-root transitions.
    std::vector<double> per_row;
    for (int y = box_px.y; y < box_px.y + box_px.height; ++y) {
      const auto* m = mask.ptr<unsigned char>(y);
      int count = 0;
      for (int x = box_px.x; x < box_px.x + box_px.width; ++x) count += m[x] && (x == 0 || !m[x - 1]);
      if (count > 0) per_row.push_back(count);
    }
    t.median_roots_per_row = sample_median(per_row);
    t.max_roots_per_row = per_row.empty() ? 0.0 : *std::max_element(per_row.begin(), per_row.end());
    const int bins = static_cast<int>(std::ceil(box_px.height / bin));
    for (int i = 0; i < bins; ++i) t.length_by_depth.push_back({i * bin, (i + 1) * bin, 0.0});

    // Every skeleton link, its length (1 or sqrt 2) and the radius at its first pixel, scaled so
    // that the links add up to the Kimura length of the whole skeleton.
    t.tips = sm.tips;
    t.branch_points = sm.branch_points;
    t.mean_diameter_px = sm.mean_diameter_px;
    std::vector<double> diameters;
    double raw = 0, volume = 0, surface = 0;
    std::vector<double> by_diameter(t.length_by_diameter.size(), 0.0), by_depth(t.length_by_depth.size(), 0.0);
    for (int y = 0; y < skeleton.rows; ++y) {
      const auto* row = skeleton.ptr<unsigned char>(y);
      for (int x = 0; x < skeleton.cols; ++x) {
        if (!row[x]) continue;
        const double d = std::max(0.0, 2.0 * distance.at<float>(y, x) - 1.0);
        diameters.push_back(d);
        double links = 0;
        links += is_set(skeleton, x + 1, y) + is_set(skeleton, x, y + 1);
        if (is_set(skeleton, x + 1, y + 1) && !is_set(skeleton, x + 1, y) && !is_set(skeleton, x, y + 1))
          links += std::sqrt(2.0);
        if (is_set(skeleton, x - 1, y + 1) && !is_set(skeleton, x - 1, y) && !is_set(skeleton, x, y + 1))
          links += std::sqrt(2.0);
        raw += links;
        const double r = 0.5 * d;
        volume += CV_PI * r * r * links;
        surface += 2.0 * CV_PI * r * links;
        std::size_t c = 0;
        while (c + 1 < by_diameter.size() && d > t.length_by_diameter[c].high) ++c;
        by_diameter[c] += links;
        const auto k = static_cast<std::size_t>(std::clamp(static_cast<int>((y - box_px.y) / bin), 0,
                                                           static_cast<int>(by_depth.size()) - 1));
        if (!by_depth.empty()) by_depth[k] += links;
      }
    }
    const double to_kimura = raw > 0 ? sm.length_px / raw : 0.0;
    for (std::size_t c = 0; c < by_diameter.size(); ++c) t.length_by_diameter[c].length_px = by_diameter[c] * to_kimura;
    for (std::size_t k = 0; k < by_depth.size(); ++k) t.length_by_depth[k].length_px = by_depth[k] * to_kimura;
    t.volume_px3 = volume * to_kimura;
    t.surface_area_px2 = surface * to_kimura;
    t.median_diameter_px = sample_median(diameters);
    t.max_diameter_px = diameters.empty() ? 0.0 : *std::max_element(diameters.begin(), diameters.end());
    t.branching_frequency_per_px = total_length_px > 0 ? t.branch_points / total_length_px : 0.0;
  }

  t.root_count = static_cast<int>(arch.roots.size());
  if (!arch.roots.empty()) {
    const RootPath& p = arch.roots.front();
    for (const RootPath& r : arch.roots) t.lateral_count += r.parent == 0;
    t.primary.found = true;
    t.primary.base = p.pixels.front();
    t.primary.tip = p.pixels.back();
    t.primary.length_px = p.length_px + distance.at<float>(p.pixels.back());
    const PathShape shape = path_shape(p);
    t.primary.tortuosity = shape.tortuosity;
    t.primary.tip_angle_deg = shape.tip_angle_deg;
    cv::Mat path = cv::Mat::zeros(skeleton.size(), CV_8UC1);
    for (const cv::Point& q : p.pixels) path.at<unsigned char>(q) = 255;
    t.primary.box = box_counting_dimension(path, box);
  }
  return t;
}

}  // namespace rootdem::analysis
