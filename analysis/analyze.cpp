#include "analysis/analyze.hpp"

#include "analysis/components.hpp"
#include <cmath>
#include <iomanip>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "analysis/rsml_trace.hpp"
#include "analysis/segmentation.hpp"
#include "common/error.hpp"

namespace rootdem::analysis {

const char* to_string(InputKind k) { return k == InputKind::mask ? "mask" : "photo"; }

namespace {

// Thinning time grows with the foreground's thickness (one pass per pixel of radius over the
// object's bounding box), so masks thicker than this are not thinned.
constexpr double kMaxThinningRadiusPx = 128.0;

std::string fixed(double v, int precision) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << v;
  return out.str();
}

void require(bool ok, const std::string& option, const std::string& given, const std::string& allowed) {
  if (!ok) throw InputError(option + ": " + given + " given, allowed " + allowed);
}

// Measures one region: foreground, skeleton, lengths, box count.
struct RegionResult {
  cv::Mat mask;
  cv::Mat distance;
  cv::Mat removed;
  cv::Mat substrate;
  cv::Mat skeleton;
  std::optional<Segmentation> segmentation;
  SkeletonMetrics metrics;
  double length_px = 0.0;
  BoxDimension box;
  bool skeletonized = false;
  std::string box_counted;
  std::vector<std::string> warnings;
};

RegionResult measure_region(const cv::Mat& region, const AnalysisOptions& o, const std::string& name) {
  RegionResult r;
  if (o.input == InputKind::photo) {
    Segmentation s = segment_roots(region, o.segmentation);
    r.mask = s.mask;
    r.removed = s.removed;
    r.substrate = s.substrate;
    s.mask.release();
    s.removed.release();
    s.substrate.release();
    r.segmentation = s;
  } else {
    r.mask = mask_foreground(region, o.segmentation.polarity == Polarity::dark);
  }
  r.distance = distance_to_background(r.mask);
  const cv::Mat& distance = r.distance;
  double max_radius = 0.0;
  cv::minMaxLoc(distance, nullptr, &max_radius);
  const bool must_thin = o.input == InputKind::photo || o.skeletonize;
  if (max_radius > kMaxThinningRadiusPx) {
    if (must_thin)
      throw InputError(name + ": foreground up to " + fixed(2 * max_radius, 0) + " px thick, allowed at most " +
                       fixed(2 * kMaxThinningRadiusPx, 0) + " px for --skeletonize (thinning time grows with thickness)");
    r.warnings.push_back("skeleton not computed: the foreground is up to " + fixed(2 * max_radius, 0) +
                         " px thick (length, tips and diameter need a root mask; see --skeletonize)");
  } else if (cv::countNonZero(r.mask) > 0) {
    r.skeleton = skeletonize(r.mask, o.thinning, distance, o.spur_extra_px);
    r.metrics = measure_skeleton(r.skeleton, distance);
    r.length_px = r.metrics.length_px;
    for (const cv::Point& tip : r.metrics.tip_points) r.length_px += distance.at<float>(tip);
  }
  r.skeletonized = must_thin;
  r.box_counted = must_thin ? "skeleton" : "mask";
  const cv::Mat counted = must_thin ? (r.skeleton.empty() ? cv::Mat::zeros(r.mask.size(), CV_8UC1) : r.skeleton) : r.mask;
  r.box = box_counting_dimension(counted, o.box);
  return r;
}

std::string region_status(const RegionResult& r, InputKind input) {
  if (input == InputKind::photo && r.segmentation && r.segmentation->objects_kept == 0)
    return "unreliable: no root found in the image (try --polarity, --max-root-width or --roi)";
  if (r.box_counted == "mask" && r.box.foreground_px == 0) return "unreliable: the mask has no foreground pixels";
  return r.box.status;
}

cv::Rect checked_roi(const AnalysisOptions& o, cv::Size size, const std::string& name) {
  const cv::Rect whole(0, 0, size.width, size.height);
  if (!o.roi) return whole;
  const cv::Rect roi = *o.roi;
  if (roi.width < 1 || roi.height < 1 || (roi & whole) != roi)
    throw InputError(name + ": --roi " + std::to_string(roi.x) + "," + std::to_string(roi.y) + "," +
                     std::to_string(roi.width) + "," + std::to_string(roi.height) + " is not inside the " +
                     std::to_string(size.width) + " x " + std::to_string(size.height) + " px image, allowed x,y >= 0, w,h >= 1 within it");
  return roi;
}

Analysis analyze_loaded(const LoadedImage& loaded, const std::string& name, const AnalysisOptions& o) {
  validate_options(o);
  Analysis a;
  Measurement& m = a.measurement;
  m.image_size = loaded.pixels.size();
  m.format = loaded.format;
  m.source_bit_depth = loaded.source_bit_depth;
  m.source_channels = loaded.source_channels;
  m.input = o.input;
  m.thinning = o.thinning;
  const cv::Rect roi = checked_roi(o, loaded.pixels.size(), name);
  if (o.roi) m.roi = roi;

  AnalysisOptions region_options = o;
  if (o.exclude_above_y_px >= 0) region_options.segmentation.exclude_above_y_px = std::max(0, o.exclude_above_y_px - roi.y);
  RegionResult r = measure_region(loaded.pixels(roi), region_options, name);
  m.segmentation = r.segmentation;
  m.foreground_px = cv::countNonZero(r.mask);
  m.skeleton = r.metrics;
  m.length_px = r.length_px;
  m.box = r.box;
  m.skeletonized = r.skeletonized;
  m.box_counted = r.box_counted;
  m.warnings = r.warnings;
  m.status = region_status(r, o.input);

  std::optional<double> from_marker;
  if (o.marker_diameter_mm && m.segmentation) {
    for (const DiscMarker& d : m.segmentation->discs)
      if (!d.cut_by_border) {
        from_marker = d.diameter_px / *o.marker_diameter_mm;
        break;
      }
    if (!from_marker)
      m.warnings.push_back("--marker-diameter-mm given but no whole calibration disc was found; the scale comes from " +
                           std::string(o.px_per_mm ? "--px-per-mm" : "the file or nowhere"));
  }
  if (o.px_per_mm) {
    m.px_per_mm = o.px_per_mm;
    m.px_per_mm_source = "option";
    if (from_marker && std::abs(*from_marker / *o.px_per_mm - 1.0) > 0.02)
      m.warnings.push_back("the calibration disc gives " + fixed(*from_marker, 4) + " px/mm, --px-per-mm " +
                           fixed(*o.px_per_mm, 4) + " is used");
  } else if (from_marker) {
    m.px_per_mm = from_marker;
    m.px_per_mm_source = "marker";
  } else if (o.use_file_resolution && loaded.px_per_mm) {
    m.px_per_mm = loaded.px_per_mm;
    m.px_per_mm_source = "file";
    m.warnings.push_back("scale " + fixed(*loaded.px_per_mm, 4) + " px/mm (" + fixed(*loaded.px_per_mm * 25.4, 1) +
                         " dpi) taken from the file's resolution tag; cameras often write a default, pass "
                         "--px-per-mm or --ignore-dpi");
  } else {
    m.px_per_mm_source = "none";
  }

  if (!r.skeleton.empty()) {
    ArchitectureOptions ao;
    const double radius = m.segmentation ? m.segmentation->typical_root_radius_px : 0.0;
    ao.min_root_length_px = std::max(8.0, o.spur_extra_px + 2.0 * radius);
    if (!r.removed.empty()) {
      cv::Mat labels, stats, centroids;
      const int n = components_with_stats(r.removed == static_cast<int>(RemovalReason::seed), labels, stats, centroids);
      for (int i = 1; i < n; ++i) ao.seeds.emplace_back(centroids.at<double>(i, 0), centroids.at<double>(i, 1));
    }
    a.architecture = decompose_skeleton(r.skeleton, ao);
    m.traits = measure_traits(r.mask, r.skeleton, r.distance, r.metrics, a.architecture, r.length_px, o.traits, m.px_per_mm, o.box);
  }

  a.images.image = loaded.pixels;
  a.images.origin = roi.tl();
  a.images.mask = r.mask;
  a.images.skeleton = r.skeleton;
  a.images.removed = r.removed;
  a.images.substrate = r.substrate;
  return a;
}

TraceComparison compare_with_trace(const std::filesystem::path& path, const Analysis& photo, const AnalysisOptions& o,
                                   cv::Mat& trace_region) {
  const RsmlTrace trace = read_rsml(path);
  TraceComparison c;
  c.path = path;
  c.roots = trace.roots;
  c.traced_length_px = trace.total_length_px;
  const cv::Size size = photo.measurement.image_size;
  c.outside_image = trace.bounds.x < -0.5 || trace.bounds.y < -0.5 || trace.bounds.br().x > size.width - 0.5 ||
                    trace.bounds.br().y > size.height - 0.5;
  const cv::Mat full = rasterise_trace(trace, size);
  const cv::Rect roi(photo.images.origin, photo.images.mask.size());
  trace_region = full(roi).clone();
  AnalysisOptions as_mask = o;
  as_mask.input = InputKind::mask;
  as_mask.skeletonize = true;
  as_mask.segmentation.polarity = Polarity::light;
  const RegionResult r = measure_region(trace_region, as_mask, path.string());
  c.skeleton = r.metrics;
  c.box = r.box;
  if (c.traced_length_px > 0) c.length_ratio = photo.measurement.length_px / c.traced_length_px;
  if (c.box.has_estimate && photo.measurement.box.has_estimate)
    c.delta_dimension = photo.measurement.box.fractal_dimension - c.box.fractal_dimension;
  const cv::Mat photo_skeleton =
      photo.images.skeleton.empty() ? cv::Mat::zeros(trace_region.size(), CV_8UC1) : photo.images.skeleton;
  const cv::Mat trace_skeleton = r.skeleton.empty() ? trace_region : r.skeleton;
  c.agreement = compare_skeleton_lengths(photo_skeleton, distance_to_background(photo.images.mask), trace_skeleton);
  return c;
}

}  // namespace

void validate_options(const AnalysisOptions& o) {
  if (o.px_per_mm)
    require(std::isfinite(*o.px_per_mm) && *o.px_per_mm > 0 && *o.px_per_mm <= 1e5, "--px-per-mm",
            fixed(*o.px_per_mm, 4), "a number > 0 and <= 100000");
  if (o.marker_diameter_mm)
    require(std::isfinite(*o.marker_diameter_mm) && *o.marker_diameter_mm > 0 && *o.marker_diameter_mm <= 1e4,
            "--marker-diameter-mm", fixed(*o.marker_diameter_mm, 3), "a number > 0 and <= 10000 (mm)");
  require(o.exclude_above_y_px >= -1 && o.exclude_above_y_px <= 1000000, "--exclude-above-y",
          std::to_string(o.exclude_above_y_px), "0 to 1000000 px");
  require(std::isfinite(o.spur_extra_px) && o.spur_extra_px >= 0 && o.spur_extra_px <= 1000, "--spur-px",
          fixed(o.spur_extra_px, 2), "0 to 1000");
  const SegmentationOptions& s = o.segmentation;
  require(s.max_root_width_px == 0 || (std::isfinite(s.max_root_width_px) && s.max_root_width_px >= 1 && s.max_root_width_px <= 1000),
          "--max-root-width", fixed(s.max_root_width_px, 2), "1 to 1000 px (0 = automatic)");
  require(std::isfinite(s.low_threshold_sigma) && s.low_threshold_sigma > 0 && s.low_threshold_sigma <= 1000,
          "--low-threshold", fixed(s.low_threshold_sigma, 2), "a number > 0 and <= 1000 (noise sigmas)");
  require(std::isfinite(s.high_threshold_sigma) && s.high_threshold_sigma >= s.low_threshold_sigma && s.high_threshold_sigma <= 1000,
          "--high-threshold", fixed(s.high_threshold_sigma, 2), "at least --low-threshold and <= 1000 (noise sigmas)");
  auto check_classes = [&](const std::vector<double>& bounds, const std::string& option) {
    bool ok = !bounds.empty() && bounds.size() <= 32;
    for (std::size_t i = 0; ok && i < bounds.size(); ++i)
      ok = std::isfinite(bounds[i]) && bounds[i] > 0 && (i == 0 || bounds[i] > bounds[i - 1]);
    std::string given;
    for (double v : bounds) given += (given.empty() ? "" : ",") + fixed(v, 3);
    require(ok, option, given.empty() ? "nothing" : given, "1 to 32 increasing numbers > 0");
  };
  check_classes(o.traits.diameter_classes_mm, "--diameter-classes-mm");
  check_classes(o.traits.diameter_classes_px, "--diameter-classes-px");
  require(std::isfinite(o.traits.depth_bin_mm) && o.traits.depth_bin_mm > 0 && o.traits.depth_bin_mm <= 1e5, "--depth-bin-mm",
          fixed(o.traits.depth_bin_mm, 3), "a number > 0 and <= 100000 (mm)");
  require(std::isfinite(o.traits.depth_bin_px) && o.traits.depth_bin_px >= 1 && o.traits.depth_bin_px <= 1e6, "--depth-bin-px",
          fixed(o.traits.depth_bin_px, 3), "a number >= 1 and <= 1000000 (px)");
  const BoxDimensionOptions& b = o.box;
  require(b.counting.offsets_per_axis >= 1 && b.counting.offsets_per_axis <= 16, "--grid-offsets",
          std::to_string(b.counting.offsets_per_axis), "1 to 16");
  require(std::isfinite(b.counting.ladder.ratio) && b.counting.ladder.ratio > 1.01 && b.counting.ladder.ratio <= 4,
          "--box-ratio", fixed(b.counting.ladder.ratio, 3), "1.01 to 4");
  require(std::isfinite(b.fit.smallest_fit_px) && b.fit.smallest_fit_px >= 1, "--min-box", fixed(b.fit.smallest_fit_px, 2),
          "a size >= 1 px");
  const bool fixed_range = b.fit.fixed_min_px > 0 || b.fit.fixed_max_px > 0;
  if (fixed_range)
    require(std::isfinite(b.fit.fixed_min_px) && std::isfinite(b.fit.fixed_max_px) && b.fit.fixed_min_px >= 1 &&
                b.fit.fixed_max_px > b.fit.fixed_min_px,
            "--fit-range", fixed(b.fit.fixed_min_px, 1) + "," + fixed(b.fit.fixed_max_px, 1), "MIN,MAX px with 1 <= MIN < MAX");
}

Analysis analyze_pixels(const cv::Mat& pixels, const AnalysisOptions& options) {
  if (pixels.empty() || pixels.depth() != CV_8U || (pixels.channels() != 1 && pixels.channels() != 3))
    throw InputError("analyze_pixels: expects a non-empty 8-bit grey or BGR image");
  LoadedImage loaded;
  loaded.pixels = pixels;
  loaded.format = "memory";
  loaded.source_channels = pixels.channels();
  return analyze_loaded(loaded, "image", options);
}

Analysis analyze_image(const std::filesystem::path& image, const AnalysisOptions& options,
                       const std::optional<std::filesystem::path>& trace) {
  validate_options(options);
  const LoadedImage loaded = load_image(image, options.limits);
  Analysis a = analyze_loaded(loaded, image.string(), options);
  a.measurement.image = image;
  if (trace) {
    a.measurement.trace = compare_with_trace(*trace, a, options, a.images.trace);
    if (a.measurement.trace->outside_image)
      a.measurement.warnings.push_back("the trace extends outside the image; those parts are not drawn");
  }
  return a;
}

}  // namespace rootdem::analysis
