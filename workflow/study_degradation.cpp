#include "workflow/study_degradation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "analysis/analyze.hpp"
#include "analysis/degrade.hpp"
#include "analysis/exact_fractals.hpp"
#include "common/atomic_file.hpp"
#include "common/plot_runner.hpp"
#include "render/frame_renderer.hpp"
#include "sim/snapshot.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

// Failure thresholds of each stage (the study's definitions, written into the JSON).
constexpr double kMaxDeltaD = 0.05;          // the accuracy the issue asks of D
constexpr double kMinSegmentationIoU = 0.7;  // segmented vs true foreground
constexpr double kMaxLengthError = 0.15;     // skeleton length vs the clean image's

constexpr int kBackgroundGrey = 70;  // a dark soil or paper background
constexpr int kRootGrey = 190;       // a light root

struct Pattern {
  std::string name;
  cv::Mat truth;  // 0/255, the object as drawn
  double width_px;  // widest stroke, what a user passes as --max-root-width
  cv::Mat photo{};  // the photograph when it is not drawn from `truth` (the renderer's photo view)
};

// A binary line drawing thickened to `width_px` and framed by a margin, so the photo pipeline sees
// a root-like stroke that does not touch the border.
cv::Mat stroke(const cv::Mat& lines, int width_px, int margin_px) {
  cv::Mat thick;
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(width_px, width_px));
  cv::dilate(lines, thick, k);
  cv::Mat out;
  cv::copyMakeBorder(thick, out, margin_px, margin_px, margin_px, margin_px, cv::BORDER_CONSTANT, 0);
  return out;
}

// A root the way the simulator leaves one: a chain of disks 0.333 mm apart, 2 mm wide behind the
// elongation zone, tapering to the 1 mm cap, wandering gently about the vertical (a persistent
// random heading pulled back towards gravity), rendered by the off-screen renderer.
Snapshot synthetic_root_snapshot(double box_w_mm, double box_h_mm, double length_mm, unsigned seed) {
  Snapshot s;
  s.box_width_mm = box_w_mm;
  s.box_height_mm = box_h_mm;
  s.surface_y_mm = box_h_mm;
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  const double step = 0.3333;
  const auto n = static_cast<std::size_t>(length_mm / step);
  double x = box_w_mm / 2, y = box_h_mm - 5, heading = -M_PI / 2;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t from_tip = n - 1 - k;
    const float r = from_tip < 4 ? 0.5f : from_tip < 9 ? 0.75f : 1.0f;
    s.root_chain.push_back(static_cast<std::uint32_t>(s.disks.size()));
    s.disks.push_back({static_cast<float>(x), static_cast<float>(y), r, DiskKind::Root, 0,
                       static_cast<std::uint8_t>(from_tip < 4 ? 0 : from_tip < 9 ? 1 : 2)});
    heading += gsl_ran_gaussian(rng, 0.06) - 0.01 * (heading + M_PI / 2);
    x = std::clamp(x + step * std::cos(heading), 3.0, box_w_mm - 3.0);
    y += step * std::sin(heading);
  }
  gsl_rng_free(rng);
  return s;
}

// The object photographed: a light stroke on a darker background through slightly soft optics
// (blur 1 px) with a little sensor noise (3 grey levels). A noiseless flat image is no photograph:
// the segmentation scales its thresholds by the measured noise, which would then be zero.
constexpr double kOpticsBlurPx = 1.0;
constexpr double kSensorNoiseGrey = 3.0;
// Soil grains around the root for the photo view: the paper's three sizes placed at random without
// overlap (with each other and the root) until `attempts` tries have been made.
void add_soil_grains(Snapshot& s, unsigned seed, int attempts) {
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  const float radii[] = {1.0f, 0.5f, 0.3f};
  std::vector<SnapshotDisk> soil;
  for (int a = 0; a < attempts; ++a) {
    const auto cls = static_cast<std::uint8_t>(gsl_rng_uniform_int(rng, 3));
    const float r = radii[cls];
    const float x = static_cast<float>(r + gsl_rng_uniform(rng) * (s.box_width_mm - 2 * r));
    const float y = static_cast<float>(r + gsl_rng_uniform(rng) * (s.box_height_mm - 2 * r));
    auto clear = [&](const SnapshotDisk& d) { return std::hypot(d.x_mm - x, d.y_mm - y) >= d.radius_mm + r; };
    if (std::all_of(soil.begin(), soil.end(), clear) && std::all_of(s.disks.begin(), s.disks.end(), clear))
      soil.push_back({x, y, r, DiskKind::Soil, 0, cls});
  }
  gsl_rng_free(rng);
  // Soil first, so the root chain's indices shift by the number of grains.
  for (auto& i : s.root_chain) i += static_cast<std::uint32_t>(soil.size());
  s.disks.insert(s.disks.begin(), soil.begin(), soil.end());
}

std::vector<Pattern> patterns(bool quick) {
  std::vector<Pattern> p;
  const int size = quick ? 640 : 900;
  p.push_back({"koch_curve", stroke(analysis::testing::koch_curve(size), 5, 40), 5});
  if (!quick) p.push_back({"vicsek", stroke(analysis::testing::vicsek_fractal(size), 3, 40), 3});
  render::RenderOptions ro;
  ro.scale_px_per_mm = 8.0;
  render::FrameRenderer renderer(ro);
  const Snapshot root = synthetic_root_snapshot(60, 130, 115, 7);
  const double root_width_px = 2.0 * ro.scale_px_per_mm;  // mature root: 2 mm
  p.push_back({"rendered_root", renderer.mask(root), root_width_px});
  if (!quick) p.push_back({"rendered_root_b", renderer.mask(synthetic_root_snapshot(60, 130, 115, 11)), root_width_px});
  // The renderer's photo view: the same root among soil grains (pores dark, grains brown).
  Snapshot in_soil = root;
  add_soil_grains(in_soil, 3, quick ? 6000 : 12000);
  cv::Mat view = renderer.photo(in_soil);
  p.push_back({"rendered_photo", renderer.mask(in_soil), root_width_px,
               analysis::add_gaussian_noise(view, kSensorNoiseGrey, 98)});
  return p;
}

cv::Mat as_photo(const cv::Mat& truth) {
  cv::Mat g(truth.size(), CV_8UC1, cv::Scalar(kBackgroundGrey));
  g.setTo(kRootGrey, truth);
  return analysis::add_gaussian_noise(analysis::gaussian_blur(g, kOpticsBlurPx), kSensorNoiseGrey, 99);
}

// Levels of each degradation, mildest first.
std::vector<double> levels(const std::string& name, bool quick) {
  if (name == "noise") return quick ? std::vector<double>{5, 20, 40, 70, 110} : std::vector<double>{5, 10, 20, 30, 45, 60, 80, 110, 150};
  if (name == "blur") return quick ? std::vector<double>{1, 2.5, 4, 7, 11} : std::vector<double>{0.7, 1.5, 2.5, 3.5, 5, 7, 9, 12, 16};
  if (name == "jpeg") return quick ? std::vector<double>{75, 30, 10, 4, 1} : std::vector<double>{90, 70, 50, 30, 15, 8, 4, 2, 1};
  if (name == "downscale") return quick ? std::vector<double>{0.7, 0.45, 0.3, 0.2, 0.13} : std::vector<double>{0.8, 0.6, 0.45, 0.35, 0.27, 0.2, 0.16, 0.12, 0.09};
  if (name == "contrast") return quick ? std::vector<double>{0.5, 0.2, 0.08, 0.04, 0.02} : std::vector<double>{0.6, 0.35, 0.2, 0.12, 0.08, 0.05, 0.035, 0.02, 0.012};
  return quick ? std::vector<double>{0.1, 0.3, 0.6, 1.0, 1.6} : std::vector<double>{0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 1.0, 1.4, 2.0};
}

double iou(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty() || a.size() != b.size()) return 0.0;
  cv::Mat i, u;
  cv::bitwise_and(a, b, i);
  cv::bitwise_or(a, b, u);
  const double nu = cv::countNonZero(u);
  return nu > 0 ? cv::countNonZero(i) / nu : 0.0;
}

struct Case {
  std::string pattern, degradation;
  int severity = 0;
  double level = 0;
  bool estimate = false;
  std::string status{};
  double d = 0, delta_d = 0, ci_half = 0, r2 = 0, seg_iou = 0, length_ratio = 0, ms = 0;
  std::string failed_stage{};  // first failing stage, or "none"
  bool unreliable() const { return status.rfind("ok", 0) != 0; }
  bool wrong() const { return !estimate || std::abs(delta_d) > kMaxDeltaD; }
};

std::string with_5_digits(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.5g", v);
  return b;
}

// One degraded photograph of a pattern through the photo pipeline, against the clean one's D and
// skeleton length; the first failing stage named.
Case degraded_case(const Pattern& p, const cv::Mat& photo, const analysis::AnalysisOptions& opt, const std::string& name,
                   std::size_t k, double level, double d0, double len0) {
  const analysis::Degradation deg{name, level};
  const cv::Mat img = analysis::apply_degradation(photo, deg, 1000 + k);
  const double scale = analysis::degradation_scale(deg);
  cv::Mat truth = p.truth;
  if (scale != 1.0) {
    truth = analysis::downscale(p.truth, scale);
    cv::threshold(truth, truth, 127, 255, cv::THRESH_BINARY);
  }
  const auto ta = std::chrono::steady_clock::now();
  Case c{p.name, name, static_cast<int>(k) + 1, level};
  try {
    analysis::AnalysisOptions o = opt;
    o.segmentation.max_root_width_px = std::max(1.0, 1.5 * p.width_px * scale);
    const analysis::Analysis a = analysis::analyze_pixels(img, o);
    const auto& m = a.measurement;
    c.estimate = m.box.has_estimate;
    c.status = m.status;
    c.d = m.box.fractal_dimension;
    c.delta_d = c.estimate ? c.d - d0 : 0.0;
    c.ci_half = 0.5 * (m.box.ci95_high - m.box.ci95_low);
    c.r2 = m.box.r_squared;
    c.seg_iou = iou(a.images.mask, truth);
    c.length_ratio = len0 > 0 ? m.length_px / scale / len0 : 0.0;
  } catch (const std::exception& e) {
    c.status = std::string("unreliable: ") + e.what();
  }
  c.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - ta).count();
  c.failed_stage = c.seg_iou < kMinSegmentationIoU                    ? "segmentation"
                   : std::abs(c.length_ratio - 1) > kMaxLengthError ? "thinning"
                   : c.wrong()                                        ? "box counting"
                                                                      : "none";
  return c;
}

// Every pattern clean (its photograph written beside the study), then under every degradation.
std::vector<Case> degrade_patterns(const fs::path& out, bool quick, nlohmann::json& clean_j) {
  analysis::AnalysisOptions opt;  // the photo pipeline with its shipped defaults
  opt.input = analysis::InputKind::photo;
  std::vector<Case> cases;
  for (const Pattern& p : patterns(quick)) {
    const cv::Mat photo = p.photo.empty() ? as_photo(p.truth) : p.photo;
    // The user states the widest root (--max-root-width), in the image's own pixels.
    opt.segmentation.max_root_width_px = 1.5 * p.width_px;
    const analysis::Analysis clean = analysis::analyze_pixels(photo, opt);
    write_via_temp(out / ("degradation_" + p.name + "_clean.png"),
                   [&](const fs::path& tmp) { cv::imwrite(tmp.string() + ".png", photo), fs::rename(tmp.string() + ".png", tmp); });
    const double d0 = clean.measurement.box.fractal_dimension;
    const double len0 = clean.measurement.length_px;
    clean_j.push_back({{"pattern", p.name},
                       {"size_px", {photo.cols, photo.rows}},
                       {"fractal_dimension", d0},
                       {"status", clean.measurement.status},
                       {"skeleton_length_px", len0}});
    std::fprintf(stderr, "[degradation] %s: clean D = %.4f (%s)\n", p.name.c_str(), d0, clean.measurement.status.c_str());
    for (const auto& name : analysis::degradation_names()) {
      const auto lv = levels(name, quick);
      for (std::size_t k = 0; k < lv.size(); ++k) cases.push_back(degraded_case(p, photo, opt, name, k, lv[k], d0, len0));
    }
  }
  return cases;
}

void write_cases_csv(const std::vector<Case>& cases, const fs::path& file) {
  std::ostringstream csv;
  csv << "pattern,degradation,severity,level,status_ok,has_estimate,fractal_dimension,delta_d,ci95_half_width,"
         "r_squared,segmentation_iou,length_ratio,failed_stage,analysis_ms,status\n";
  for (const Case& c : cases) {
    std::string st = c.status;
    for (char& ch : st)
      if (ch == ',' || ch == '\n' || ch == '"') ch = ';';
    csv << c.pattern << ',' << c.degradation << ',' << c.severity << ',' << with_5_digits(c.level) << ','
        << (c.unreliable() ? 0 : 1) << ',' << (c.estimate ? 1 : 0) << ',' << with_5_digits(c.d) << ','
        << with_5_digits(c.delta_d) << ',' << with_5_digits(c.ci_half) << ',' << with_5_digits(c.r2) << ','
        << with_5_digits(c.seg_iou) << ',' << with_5_digits(c.length_ratio) << ',' << c.failed_stage << ','
        << with_5_digits(c.ms) << ",\"" << st << "\"\n";
  }
  write_file_atomic(file, csv.str());
}

struct SeriesSummary {
  nlohmann::json series = nlohmann::json::array(), silent = nlohmann::json::array();
  int in_time = 0, total = 0, silent_cases = 0;
};

// Per pattern and degradation: the mildest level at which D is wrong, the mildest flagged one.
SeriesSummary summarise_series(const std::vector<Case>& cases) {
  SeriesSummary s;
  for (std::size_t i = 0; i < cases.size();) {
    std::size_t j = i;
    while (j < cases.size() && cases[j].pattern == cases[i].pattern && cases[j].degradation == cases[i].degradation) ++j;
    int first_wrong = 0, first_flag = 0;
    std::string first_stage = "none";
    for (std::size_t k = i; k < j; ++k) {
      if (!first_wrong && cases[k].wrong()) first_wrong = cases[k].severity;
      if (!first_flag && cases[k].unreliable()) first_flag = cases[k].severity;
      if (first_stage == "none" && cases[k].failed_stage != "none") first_stage = cases[k].failed_stage;
      if (!cases[k].unreliable() && cases[k].wrong()) {
        ++s.silent_cases;
        s.silent.push_back({{"pattern", cases[k].pattern}, {"degradation", cases[k].degradation},
                            {"level", cases[k].level}, {"delta_d", cases[k].delta_d}});
      }
    }
    const bool ok = first_wrong == 0 || (first_flag != 0 && first_flag <= first_wrong);
    s.in_time += ok;
    ++s.total;
    auto level_at = [&](int sev) { return sev ? nlohmann::json(cases[i + static_cast<std::size_t>(sev - 1)].level) : nlohmann::json(nullptr); };
    s.series.push_back({{"pattern", cases[i].pattern},
                        {"degradation", cases[i].degradation},
                        {"first_level_delta_d_over_0_05", level_at(first_wrong)},
                        {"first_level_flagged_unreliable", level_at(first_flag)},
                        {"first_failing_stage", first_stage},
                        {"flagged_before_error", ok}});
    i = j;
  }
  return s;
}

// Where the rendered root (the simulator's own output, as a mask-like photo and as the photo view
// among grains) first fails, per degradation: the mildest level at which a stage fails or D is off
// by more than 0.05. Each is also appended to `headline`.
nlohmann::json rendered_root_limits(const std::vector<Case>& cases, nlohmann::json& headline) {
  nlohmann::json limits = nlohmann::json::object();
  for (const char* pattern : {"rendered_root", "rendered_photo"}) {
    for (const auto& name : analysis::degradation_names()) {
      std::string text = "no failure in the range tried";
      for (const Case& c : cases)
        if (c.pattern == pattern && c.degradation == name && (c.failed_stage != "none" || c.wrong())) {
          text = with_5_digits(c.level) + " (" + c.failed_stage + (c.wrong() ? ", |ΔD| > 0.05" : ", |ΔD| <= 0.05") +
                 (c.unreliable() ? ", flagged)" : ", not flagged)");
          break;
        }
      limits[pattern][name] = text;
      headline.push_back({{"label", std::string(pattern) + " fails at " + name + " level"}, {"value", text}});
    }
  }
  return limits;
}

}  // namespace

nlohmann::json run_degradation_study(const fs::path& out, bool quick) {
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json clean_j = nlohmann::json::array();
  const std::vector<Case> cases = degrade_patterns(out, quick, clean_j);
  write_cases_csv(cases, out / "degradation.csv");
  run_plot_script("study_degradation.py", {(out / "degradation.csv").string(), (out / "analysis_degradation_dimension_error.png").string(),
                                            (out / "analysis_degradation_stages.png").string()});
  const SeriesSummary s = summarise_series(cases);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j;
  j["base_photo"] = {{"background_grey", kBackgroundGrey}, {"root_grey", kRootGrey},
                     {"optics_blur_px", kOpticsBlurPx}, {"sensor_noise_grey", kSensorNoiseGrey}};
  j["thresholds"] = {{"max_abs_delta_d", kMaxDeltaD},
                     {"min_segmentation_iou", kMinSegmentationIoU},
                     {"max_length_error", kMaxLengthError}};
  j["clean"] = clean_j;
  j["series"] = s.series;
  j["silent_failures"] = s.silent;
  j["flagged_before_error"] = s.in_time;
  j["series_count"] = s.total;
  j["cases"] = cases.size();
  j["wall_time_s"] = wall;
  j["headline"] = nlohmann::json::array(
      {{{"label", "analysis: status flags 'unreliable' before |ΔD| > 0.05"}, {"value", std::to_string(s.in_time) + "/" + std::to_string(s.total) + " series"}},
       {{"label", "analysis: silent failures (status ok, |ΔD| > 0.05)"}, {"value", s.silent_cases}}});
  j["rendered_root_failure_levels"] = rendered_root_limits(cases, j["headline"]);
  std::fprintf(stderr, "[degradation] %zu cases, flagged in time %d/%d, silent failures %d (%.0f s)\n", cases.size(),
               s.in_time, s.total, s.silent_cases, wall);
  return j;
}

}  // namespace rootdem::workflow
