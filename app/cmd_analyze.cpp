// `rootdem analyze IMAGE... --out DIR`: measures photographs or masks (DESIGN.md section 4).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <opencv2/core/utils/logger.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/analyze.hpp"
#include "app/commands.hpp"
#include "common/error.hpp"
#include "workflow/analyze_images.hpp"

namespace rootdem::cli {

namespace {

namespace fs = std::filesystem;
namespace an = rootdem::analysis;

struct AnalyzeArgs {
  std::vector<std::string> images;
  std::string out;
  std::string input = "photo";
  bool skeletonize = false;
  std::string polarity = "auto";
  std::string thinning = "zhang-suen";
  std::string threshold = "hysteresis";
  std::optional<double> px_per_mm;
  bool ignore_dpi = false;
  std::string roi;
  std::vector<std::string> traces;
  double max_root_width = 0;
  double low_threshold = an::SegmentationOptions{}.low_threshold_sigma;
  double high_threshold = an::SegmentationOptions{}.high_threshold_sigma;
  double spur_px = an::AnalysisOptions{}.spur_extra_px;
  std::string fit_range;
  double min_box = an::FitRangeOptions{}.smallest_fit_px;
  int grid_offsets = an::BoxCountingOptions{}.offsets_per_axis;
  double max_megapixels = an::ImageLimits{}.max_megapixels;
  bool no_plot = false;
  bool debug = false;
  bool rsml = false;
  int exclude_above_y = -1;
  std::string diameter_classes_mm, diameter_classes_px;
  double depth_bin_mm = an::TraitOptions{}.depth_bin_mm;
  double depth_bin_px = an::TraitOptions{}.depth_bin_px;
  std::optional<double> marker_diameter_mm;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) parts.push_back(part);
  return parts;
}

std::optional<cv::Rect> parse_roi(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const std::vector<std::string> parts = split(text, ',');
  int v[4] = {0, 0, 0, 0};
  bool ok = parts.size() == 4;
  for (std::size_t i = 0; ok && i < 4; ++i) {
    std::size_t used = 0;
    try {
      v[i] = std::stoi(parts[i], &used);
    } catch (const std::exception&) {
      ok = false;
    }
    ok = ok && used == parts[i].size();
  }
  if (!ok) throw InputError("--roi: '" + text + "' given, allowed x,y,w,h (four whole numbers, pixels)");
  return cv::Rect(v[0], v[1], v[2], v[3]);
}

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  std::vector<double> values;
  for (const std::string& part : split(text, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size())
      throw InputError(option + ": '" + text + "' given, allowed increasing numbers separated by commas (e.g. 0.5,1,2)");
    values.push_back(v);
  }
  return values;
}

std::pair<double, double> parse_range(const std::string& text) {
  const std::vector<std::string> parts = split(text, ',');
  try {
    std::size_t a = 0, b = 0;
    if (parts.size() == 2) {
      const double lo = std::stod(parts[0], &a), hi = std::stod(parts[1], &b);
      if (a == parts[0].size() && b == parts[1].size()) return {lo, hi};
    }
  } catch (const std::exception&) {
  }
  throw InputError("--fit-range: '" + text + "' given, allowed MIN,MAX box sizes in px");
}

an::AnalysisOptions to_options(const AnalyzeArgs& a) {
  an::AnalysisOptions o;
  o.input = a.input == "mask" ? an::InputKind::mask : an::InputKind::photo;
  o.skeletonize = a.skeletonize;
  o.thinning = a.thinning == "guo-hall" ? an::ThinningMethod::guo_hall : an::ThinningMethod::zhang_suen;
  o.segmentation.polarity = a.polarity == "dark"    ? an::Polarity::dark
                            : a.polarity == "light" ? an::Polarity::light
                                                    : an::Polarity::automatic;
  o.segmentation.threshold = a.threshold == "otsu"       ? an::ThresholdMethod::otsu
                             : a.threshold == "adaptive" ? an::ThresholdMethod::adaptive
                                                         : an::ThresholdMethod::hysteresis;
  o.segmentation.max_root_width_px = a.max_root_width;
  o.segmentation.low_threshold_sigma = a.low_threshold;
  o.segmentation.high_threshold_sigma = a.high_threshold;
  o.spur_extra_px = a.spur_px;
  o.px_per_mm = a.px_per_mm;
  o.use_file_resolution = !a.ignore_dpi;
  o.roi = parse_roi(a.roi);
  o.exclude_above_y_px = a.exclude_above_y;
  if (!a.diameter_classes_mm.empty()) o.traits.diameter_classes_mm = parse_list(a.diameter_classes_mm, "--diameter-classes-mm");
  if (!a.diameter_classes_px.empty()) o.traits.diameter_classes_px = parse_list(a.diameter_classes_px, "--diameter-classes-px");
  o.traits.depth_bin_mm = a.depth_bin_mm;
  o.traits.depth_bin_px = a.depth_bin_px;
  o.marker_diameter_mm = a.marker_diameter_mm;
  if (!a.fit_range.empty()) std::tie(o.box.fit.fixed_min_px, o.box.fit.fixed_max_px) = parse_range(a.fit_range);
  o.box.fit.smallest_fit_px = a.min_box;
  o.box.counting.offsets_per_axis = a.grid_offsets;
  if (!(a.max_megapixels > 0 && a.max_megapixels <= 10000))
    throw InputError("--max-megapixels: " + std::to_string(a.max_megapixels) + " given, allowed > 0 and <= 10000");
  o.limits.max_megapixels = a.max_megapixels;
  if (a.skeletonize && o.input != an::InputKind::mask)
    throw InputError("--skeletonize: given with --input photo, allowed only with --input mask (photos are always thinned)");
  an::validate_options(o);
  return o;
}

std::string one_line(const an::Measurement& m) {
  std::ostringstream out;
  out << m.image.filename().string() << ": ";
  if (m.box.has_estimate) {
    out << std::fixed << std::setprecision(4) << "D = " << m.box.fractal_dimension << " [" << m.box.ci95_low << ", "
        << m.box.ci95_high << "]";
  } else {
    out << "D = n/a";
  }
  out << std::setprecision(1) << ", length " << m.length_px << " px";
  if (m.px_per_mm) out << " = " << std::setprecision(2) << m.length_px / *m.px_per_mm << " mm";
  if (m.trace && m.trace->box.has_estimate)
    out << std::setprecision(4) << "; trace D = " << m.trace->box.fractal_dimension << ", length ratio "
        << std::setprecision(3) << m.trace->length_ratio;
  out << "; " << m.status;
  return out.str();
}

void run_analyze(const AnalyzeArgs& args) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  workflow::ImageCallbacks on;
  on.measured = [](const an::Measurement& m) {
    std::cout << one_line(m) << "\n";
    for (const std::string& w : m.warnings) std::cout << "  warning: " << w << "\n";
  };
  on.failed = [](const std::string& error) { std::cerr << "rootdem: error: " << error << "\n"; };
  workflow::analyze_images(to_options(args), {args.images, args.out, args.traces, args.debug, args.rsml, !args.no_plot}, on);
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* sub = app.add_subcommand("analyze", "Measure root photographs or masks: fractal dimension, length, tips");
  sub->add_option("images", args->images, "Images (PNG, JPEG, TIFF; 8/16-bit; grey or colour)")->required();
  sub->add_option("--out", args->out, "Output directory (<stem>.json, <stem>_overlay.png, <stem>_loglog.png, summary.csv)")
      ->required();
  sub->add_option("--input", args->input, "photo: segment, thin, box-count the skeleton; mask: box-count the foreground")
      ->check(CLI::IsMember({"photo", "mask"}));
  sub->add_flag("--skeletonize", args->skeletonize, "With --input mask: thin the mask before box counting");
  sub->add_option("--polarity", args->polarity, "Roots lighter (light) or darker (dark) than the background")
      ->check(CLI::IsMember({"auto", "dark", "light"}));
  sub->add_option("--thinning", args->thinning, "Thinning of OpenCV contrib (ximgproc)")
      ->check(CLI::IsMember({"zhang-suen", "guo-hall"}));
  sub->add_option("--threshold", args->threshold, "hysteresis (line filter), otsu or adaptive")
      ->check(CLI::IsMember({"hysteresis", "otsu", "adaptive"}));
  sub->add_option("--px-per-mm", args->px_per_mm, "Scale; without it (or a resolution tag) results stay in px");
  sub->add_flag("--ignore-dpi", args->ignore_dpi, "Ignore the file's resolution tag");
  sub->add_option("--roi", args->roi, "Region of interest x,y,w,h (px)");
  sub->add_option("--trace", args->traces, "Hand-traced RSML (pixel coordinates) to compare with; matched by stem");
  sub->add_option("--max-root-width", args->max_root_width, "Widest root in px (default 0.5 % of the short side, >= 8)");
  sub->add_option("--low-threshold", args->low_threshold, "Hysteresis low threshold, noise sigmas");
  sub->add_option("--high-threshold", args->high_threshold, "Hysteresis high threshold, noise sigmas");
  sub->add_option("--spur-px", args->spur_px, "Spurs shorter than the root radius plus this are pruned");
  sub->add_option("--fit-range", args->fit_range, "Fixed box-size range MIN,MAX (px) instead of the automatic one");
  sub->add_option("--min-box", args->min_box, "Smallest box size fitted (px)");
  sub->add_option("--grid-offsets", args->grid_offsets, "Grid positions per axis for the minimum count (the grid-position error)");
  sub->add_option("--max-megapixels", args->max_megapixels, "Refuse larger images (read from the header)");
  sub->add_flag("--no-plot", args->no_plot, "Skip the log-log PNGs (matplotlib)");
  sub->add_flag("--debug", args->debug,
                "Also write <stem>_debug.png: every removed object coloured by why (border, frame, marker, label, seed, shoot...)");
  sub->add_option("--exclude-above-y", args->exclude_above_y, "Ignore everything above this image row (px)");
  sub->add_flag("--rsml", args->rsml, "Also write <stem>.rsml: the measured root system (primary root, laterals), pixels");
  sub->add_option("--diameter-classes-mm", args->diameter_classes_mm,
                  "Upper bounds of the diameter classes for length by diameter, mm (default 2,5 as RhizoVision)");
  sub->add_option("--diameter-classes-px", args->diameter_classes_px,
                  "The same in px, used when the scale is unknown (default 4,8)");
  sub->add_option("--depth-bin-mm", args->depth_bin_mm, "Depth bin for length by depth, mm (scaled images)");
  sub->add_option("--depth-bin-px", args->depth_bin_px, "Depth bin for length by depth, px (unscaled images)");
  sub->add_option("--marker-diameter-mm", args->marker_diameter_mm,
                  "Diameter of the calibration disc in the photo: the disc found gives the scale (px/mm)");
  sub->callback([args]() { run_analyze(*args); });
}

}  // namespace rootdem::cli
