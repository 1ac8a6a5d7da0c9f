#include "analysis/segmentation.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "analysis/solid_objects.hpp"
#include "analysis/green_tissue.hpp"
#include "analysis/illumination.hpp"
#include "analysis/label_detector.hpp"
#include "analysis/line_filter.hpp"
#include "analysis/mask_holes.hpp"
#include "analysis/object_filter.hpp"
#include "analysis/photo_feature.hpp"
#include "analysis/polarity.hpp"
#include "analysis/seed_detector.hpp"
#include "analysis/skeleton_metrics.hpp"
#include "analysis/stem_detector.hpp"
#include "analysis/straight_edges.hpp"
#include "analysis/threshold.hpp"

namespace rootdem::analysis {

const char* to_string(Polarity p) {
  switch (p) {
    case Polarity::automatic: return "auto";
    case Polarity::light: return "light";
    case Polarity::dark: return "dark";
  }
  return "?";
}

const char* to_string(ThresholdMethod t) {
  switch (t) {
    case ThresholdMethod::hysteresis: return "hysteresis";
    case ThresholdMethod::otsu: return "otsu";
    case ThresholdMethod::adaptive: return "adaptive";
  }
  return "?";
}

namespace {

// Background saturation above which the colour cue is used (blue paper is ~0.8, grey soil < 0.2).
constexpr double kColouredBackground = 0.35;

// Median grey of `image` over the pixels set in `where`.
int median_over(const cv::Mat& image, const cv::Mat& where) {
  cv::Mat hist;
  const int channels[] = {0};
  const int bins[] = {256};
  const float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::calcHist(&image, 1, channels, where, hist, 1, bins, ranges);
  const double total = cv::sum(hist)[0];
  double seen = 0;
  for (int v = 0; v < 256; ++v) {
    seen += hist.at<float>(v);
    if (seen > total / 2) return v;
  }
  return 255;
}

}  // namespace

SegmentationOptions resolve_segmentation_options(const SegmentationOptions& options, cv::Size size) {
  SegmentationOptions o = options;
  const double short_side = std::min(size.width, size.height);
  if (!(o.max_root_width_px > 0)) o.max_root_width_px = std::max(8.0, 0.005 * short_side);
  if (!(o.background_window_px > 0)) o.background_window_px = std::max(4.0 * o.max_root_width_px, short_side / 8.0);
  if (!(o.min_object_area_px > 0)) o.min_object_area_px = 4.0 * o.max_root_width_px;
  if (!(o.max_hole_area_px > 0)) o.max_hole_area_px = o.max_root_width_px * o.max_root_width_px;
  return o;
}

Segmentation segment_roots(const cv::Mat& image, const SegmentationOptions& options) {
  const SegmentationOptions o = resolve_segmentation_options(options, image.size());
  Segmentation s;
  s.removed = cv::Mat::zeros(image.size(), CV_8UC1);

  const cv::Mat grey = root_feature(image, false);
  const NonRootOptions& nr = o.non_roots;
  // The region of the background's brightness (agar inside a plate's frame, a scan's paper): the
  // frame's bright or dark bars must not decide the polarity, nor pass for roots.
  cv::Mat grey_region;
  if (nr.frames) grey_region = grey_substrate(grey, o.max_root_width_px);
  if (!grey_region.empty() && cv::countNonZero(grey_region) == static_cast<int>(grey_region.total())) grey_region.release();
  // Calibration discs, labels and rulers, from the image itself: flattened away before anything
  // looks for lines, so that their rims neither decide the polarity nor become roots.
  cv::Mat solid_region;
  SolidObjects solid;
  if (nr.discs || nr.labels) {
    DiscMarkerOptions d;
    d.min_diameter_px = std::max(12.0, 1.5 * o.max_root_width_px);
    LabelOptions l;
    l.min_side_px = std::max(12.0, 1.5 * o.max_root_width_px);
    solid = find_solid_objects(grey, d, l);
    if (!nr.discs) solid.discs.clear();
    solid_region = cv::Mat::zeros(image.size(), CV_8UC1);
    if (nr.discs) solid_region |= solid.disc_region;
    if (nr.labels) solid_region |= solid.label_region;
    if (cv::countNonZero(solid_region) == 0) solid_region.release();
  }
  // Pixels that are neither substrate nor solid objects take the substrate's median grey.
  auto flattened = [&](const cv::Mat& img, const cv::Mat& region) {
    cv::Mat off;
    if (!region.empty()) off = region == 0;
    if (!solid_region.empty()) {
      if (off.empty()) {
        off = solid_region.clone();
      } else {
        off |= solid_region;
      }
    }
    if (off.empty() || cv::countNonZero(off) == static_cast<int>(off.total())) return img;
    cv::Mat flat = img.clone();
    flat.setTo(median_over(img, off == 0), off);
    return flat;
  };
  s.polarity = o.polarity;
  if (s.polarity == Polarity::automatic) {
    s.polarity = detect_polarity(flattened(grey, grey_region), o.max_root_width_px);
    s.polarity_detected = true;
  }
  // The colour cue favours whitish roots, so it serves light roots on a saturated background.
  s.colour_cue_used = image.channels() == 3 && s.polarity == Polarity::light &&
                      (o.colour_cue == ColourCue::on ||
                       (o.colour_cue == ColourCue::automatic && background_saturation(image) > kColouredBackground));
  cv::Mat feature = s.colour_cue_used ? root_feature(image, true, grey) : grey.clone();
  if (s.polarity == Polarity::dark) cv::bitwise_not(feature, feature);  // roots bright from here on

  // Where roots can be: the coloured paper, or the region of the background's brightness (agar
  // inside a plate's frame). Off it the background estimate sees the substrate's median, so its
  // edge leaves no step in the flattened image.
  cv::Mat substrate;
  if (nr.frames) substrate = s.colour_cue_used ? coloured_substrate(image, o.max_root_width_px) : grey_region;
  if (!substrate.empty() && (cv::countNonZero(substrate) == static_cast<int>(substrate.total()) || cv::countNonZero(substrate) == 0))
    substrate.release();
  s.substrate = substrate;
  const cv::Mat for_background = flattened(feature, substrate);
  // Discs and labels on the substrate; off it they are frame (the bars of a tray, the strip that
  // holds the paper), whatever their shape. Every disc found still gives the scale.
  s.discs = solid.discs;
  if (nr.discs) mark_removed(s.removed, solid_region_within(solid, true, substrate, image.size()), RemovalReason::disc_marker);
  if (nr.labels) mark_removed(s.removed, solid_region_within(solid, false, substrate, image.size()), RemovalReason::label);
  cv::Mat plain;
  for_background.convertTo(plain, CV_32F);
  Thresholded t;
  if (o.threshold == ThresholdMethod::hysteresis) {
    // The Hessian ignores slow shading, so the line filter needs no flattening.
    cv::Mat lines = bright_line_strength(plain, line_scales_for_width(o.max_root_width_px));
    const NoiseLevel noise = noise_level(lines);
    s.noise_sigma = noise.sigma;
    lines -= static_cast<float>(noise.median);
    t = threshold_roots(lines, noise.sigma, o.threshold, o, o.max_root_width_px, substrate);
  } else {
    cv::Mat flat;
    if (o.smoothing_sigma_px > 0) {
      cv::GaussianBlur(plain, flat, cv::Size(), o.smoothing_sigma_px);
    } else {
      flat = plain;
    }
    cv::subtract(flat, estimate_background(for_background, o.background_window_px), flat);
    s.noise_sigma = robust_sigma(flat);
    t = threshold_roots(flat, s.noise_sigma, o.threshold, o, o.max_root_width_px, substrate);
  }
  s.low_threshold = t.low;
  s.high_threshold = t.high;
  cv::Mat& mask = t.mask;

  // Each detector marks what it removes; the first reason given to a pixel stands.
  auto remove = [&](const cv::Mat& where, RemovalReason why) {
    if (where.empty() || cv::countNonZero(where) == 0) return;  // most detectors find nothing
    const auto code = static_cast<unsigned char>(why);
    for (int y = 0; y < mask.rows; ++y) {
      const auto* w = where.ptr<unsigned char>(y);
      auto* m = mask.ptr<unsigned char>(y);
      auto* r = s.removed.ptr<unsigned char>(y);
      for (int x = 0; x < mask.cols; ++x)
        if (m[x] && w[x]) {
          m[x] = 0;
          if (!r[x]) r[x] = code;
        }
    }
  };
  if (o.exclude_above_y_px > 0) {
    cv::Mat above = cv::Mat::zeros(mask.size(), CV_8UC1);
    above.rowRange(0, std::min(o.exclude_above_y_px, mask.rows)).setTo(255);
    remove(above, RemovalReason::excluded);
  }
  cv::Mat edges;
  if (!substrate.empty()) {
    // The substrate's edge is a step that the line filter sees as a ridge beside it; a band about
    // half its widest scale either side is cleared so the artefact cannot join a root ending there.
    cv::morphologyEx(substrate, edges, cv::MORPH_GRADIENT, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    const double widest_scale = line_scales_for_width(o.max_root_width_px).back();
    const int band = 2 * static_cast<int>(std::ceil(0.5 * widest_scale + 1.0)) + 1;
    cv::Mat cleared;
    cv::dilate(edges, cleared, cv::getStructuringElement(cv::MORPH_RECT, {band, band}));
    remove(cleared, RemovalReason::frame);
  }
  if (nr.shoots) {
    // Grown by half the widest root: the line filter's response reaches that far past a shoot.
    cv::Mat green = find_green_tissue(image);
    const int grow = 2 * static_cast<int>(std::ceil(0.5 * o.max_root_width_px)) + 1;
    if (cv::countNonZero(green) > 0) cv::dilate(green, green, cv::getStructuringElement(cv::MORPH_ELLIPSE, {grow, grow}));
    remove(green, RemovalReason::shoot);
  }
  if (nr.straight_edges) {
    const cv::Mat straight = find_straight_edges(mask);
    remove(straight, RemovalReason::straight_edge);
    remove(region_above_surface(straight, mask), RemovalReason::above_surface);
  }
  {
    const cv::Mat distance = distance_to_background(mask);
    s.typical_root_radius_px = typical_root_radius(distance);
    if (nr.seeds || nr.stems) {
      // Seeds and stems are thick, and the line filter sees their rims: holes whose inside looks
      // like the roots (up to a large seed's area) are filled first, once for both.
      const double max_hole_area_px = 25.0 * o.max_root_width_px * o.max_root_width_px;
      const cv::Mat filled = fill_solid_holes(mask, for_background, max_hole_area_px);
      const cv::Mat filled_distance = filled.data == mask.data ? distance : distance_to_background(filled);
      const cv::Mat seeds = nr.seeds ? find_seeds(filled, filled_distance, s.typical_root_radius_px) : cv::Mat();
      // Stems are looked for without the seeds' pixels (the distance map still counts them, which
      // matters only next to a seed, where crowns have no stems), before anything is removed.
      const cv::Mat stems =
          nr.stems ? find_cut_stems(seeds.empty() ? filled : filled & ~seeds, filled_distance, s.typical_root_radius_px)
                   : cv::Mat();
      remove(seeds, RemovalReason::seed);
      remove(stems, RemovalReason::stem);
    }
  }

  ObjectFilterOptions filter;
  filter.min_area_px = o.min_object_area_px;
  filter.min_elongation = o.min_elongation;
  filter.max_hole_area_px = o.max_hole_area_px;
  filter.remove_border_objects = o.remove_border_objects;
  if (nr.handwriting) filter.max_letter_height_px = std::max(12.0, 0.1 * std::min(image.cols, image.rows));
  ObjectFilterResult objects = filter_root_objects(mask, filter, edges);
  merge_removed(s.removed, objects.reasons);
  s.mask = objects.mask;
  s.objects_kept = objects.kept;
  s.objects_removed_small = objects.removed_small;
  s.objects_removed_shape = objects.removed_shape;
  s.objects_removed_border = objects.removed_border;
  s.removed_objects = count_removed_objects(s.removed);
  return s;
}

}  // namespace rootdem::analysis
