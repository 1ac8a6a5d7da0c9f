#include "workflow/analysis_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>
#include <vector>

#include "analysis/analyze.hpp"
#include "analysis/box_dimension.hpp"
#include "analysis/image_io.hpp"
#include "analysis/segmentation.hpp"
#include "analysis/skeleton.hpp"
#include "analysis/skeleton_metrics.hpp"
#include "common/error.hpp"
#include "common/program_paths.hpp"
#include "workflow/elapsed.hpp"
#include "workflow/machine_info.hpp"
#include "workflow/memory_reuse.hpp"
#include "workflow/sample_stats.hpp"

namespace rootdem::workflow {

namespace {

namespace an = rootdem::analysis;
using Clock = std::chrono::steady_clock;
using StageTimes = std::map<std::string, std::vector<double>>;

// White roots on blue germination paper with grain and uneven light, like the RootNav photos:
// a wandering main root, laterals alternating sides, 1 grey level of JPEG-like grain per pixel.
cv::Mat synthetic_root_photo(int size) {
  cv::RNG rng(20240605);
  cv::Mat photo(size, size, CV_8UC3);
  rng.fill(photo, cv::RNG::NORMAL, cv::Scalar(210, 68, 48), cv::Scalar(4, 4, 4));
  cv::Mat shade(size, size, CV_32F);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) shade.at<float>(y, x) = 0.85f + 0.15f * static_cast<float>(x + y) / (2.0f * size);
  std::vector<cv::Mat> channels;
  cv::split(photo, channels);
  for (cv::Mat& c : channels) {
    cv::Mat f;
    c.convertTo(f, CV_32F);
    f = f.mul(shade);
    f.convertTo(c, CV_8U);
  }
  cv::merge(channels, photo);
  const cv::Scalar root(225, 228, 232);
  cv::Point2d p(size * 0.5, size * 0.05);
  double angle = CV_PI / 2;
  int step = 0;
  while (p.y < size * 0.92) {
    angle += rng.gaussian(0.05);
    angle = std::clamp(angle, CV_PI / 3, 2 * CV_PI / 3);
    const cv::Point2d q = p + 8.0 * cv::Point2d(std::cos(angle), std::sin(angle));
    cv::line(photo, p, q, root, 6, cv::LINE_AA);
    if (++step % 7 == 0 && p.y < size * 0.75) {
      const double side = (step / 7) % 2 ? 1.0 : -1.0;
      double a = angle + side * rng.uniform(0.8, 1.3);
      cv::Point2d l = p;
      const int n = rng.uniform(10, 45);
      for (int i = 0; i < n; ++i) {
        a += rng.gaussian(0.08);
        const cv::Point2d m = l + 8.0 * cv::Point2d(std::cos(a), std::sin(a));
        cv::line(photo, l, m, root, 3, cv::LINE_AA);
        l = m;
      }
    }
    p = q;
  }
  cv::GaussianBlur(photo, photo, cv::Size(), 0.8);
  return photo;
}

void validate(const AnalysisBenchOptions& args) {
  if (args.size < 256 || args.size > 8192)
    throw InputError("--size: " + std::to_string(args.size) + " given, allowed 256 to 8192 px");
  if (args.repeat < 1 || args.repeat > 100)
    throw InputError("--repeat: " + std::to_string(args.repeat) + " given, allowed 1 to 100");
  if (args.threads < 0 || args.threads > 256)
    throw InputError("--threads: " + std::to_string(args.threads) + " given, allowed 0 (default) to 256");
}

struct PipelineResult {
  double fractal_dimension = 0, length_px = 0;
};

// One pass of the photo pipeline from the JPEG bytes, each stage's wall time appended to `times`.
PipelineResult time_pipeline(const std::vector<unsigned char>& jpeg, const an::AnalysisOptions& options, StageTimes& times) {
  auto t = Clock::now();
  const auto t0 = t;
  const double cpu0 = process_cpu_ms();
  const cv::Mat decoded = cv::imdecode(jpeg, cv::IMREAD_UNCHANGED);
  times["decode"].push_back(ms_since(t));
  t = Clock::now();
  const an::Segmentation seg = an::segment_roots(decoded, options.segmentation);
  times["segment"].push_back(ms_since(t));
  t = Clock::now();
  const cv::Mat distance = an::distance_to_background(seg.mask);
  const cv::Mat thinned = an::thin(seg.mask, options.thinning, distance);
  times["thin"].push_back(ms_since(t));
  t = Clock::now();
  cv::Mat cleaned = thinned.clone();
  an::remove_staircase_corners(cleaned);
  const cv::Mat skeleton = an::prune_spurs(cleaned, distance, options.spur_extra_px);
  times["prune"].push_back(ms_since(t));
  t = Clock::now();
  const an::SkeletonMetrics metrics = an::measure_skeleton(skeleton, distance);
  times["measure"].push_back(ms_since(t));
  t = Clock::now();
  const an::BoxDimension box = an::box_counting_dimension(skeleton, options.box);
  times["box_count"].push_back(ms_since(t));
  times["pipeline"].push_back(ms_since(t0));
  times["pipeline_cpu"].push_back(process_cpu_ms() - cpu0);
  return {box.fractal_dimension, metrics.length_px};
}

}  // namespace

nlohmann::json run_analysis_bench(const AnalysisBenchOptions& args) {
  validate(args);
  reuse_freed_memory();
  if (args.threads > 0) cv::setNumThreads(args.threads);
  cv::Mat photo;
  std::string source = "synthetic";
  if (!args.photo.empty()) {
    cv::resize(an::load_image(args.photo).pixels, photo, cv::Size(args.size, args.size), 0, 0, cv::INTER_AREA);
    source = args.photo;
  } else {
    photo = synthetic_root_photo(args.size);
  }
  std::vector<unsigned char> jpeg;
  cv::imencode(".jpg", photo, jpeg, {cv::IMWRITE_JPEG_QUALITY, 92});

  const an::AnalysisOptions options;
  StageTimes times;
  PipelineResult result;
  for (int run = 0; run <= args.repeat; ++run) result = time_pipeline(jpeg, options, times);  // run 0 is the cold run
  cv::Mat dense = cv::Mat::zeros(args.size, args.size, CV_8UC1);
  cv::circle(dense, {args.size / 2, args.size / 2}, args.size * 9 / 20, 255, cv::FILLED);
  for (int run = 0; run <= args.repeat; ++run) {
    const auto t = Clock::now();
    (void)an::box_counting_dimension(dense, options.box);
    times["box_count_dense_disc"].push_back(ms_since(t));
  }

  nlohmann::json report;
  report["source"] = source;
  report["size_px"] = args.size;
  report["repeat"] = args.repeat;
  report["opencv_threads"] = cv::getNumThreads();
  report["hardware_threads"] = std::thread::hardware_concurrency();
  report["rootdem_version"] = rootdem_version();
  report["fractal_dimension"] = result.fractal_dimension;
  report["skeleton_length_px"] = result.length_px;
  for (const auto& [stage, v] : times) {
    report["cold_ms"][stage] = v.front();
    report["warm_median_ms"][stage] = median(std::vector<double>(v.begin() + 1, v.end()));
  }
  // The whole pipeline with its non-root filters on (the first target, 500 ms, was set before they
  // existed), and the box count alone; warm medians on one core.
  constexpr double kPipelineTargetMs = 250, kBoxCountTargetMs = 50;
  report["targets_ms"] = {{"pipeline", kPipelineTargetMs}, {"box_count", kBoxCountTargetMs}};
  report["note"] = "pipeline_cpu is CPU time summed over threads; wall times include waiting for cores";
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) report["load_average_1min"] = load[0];
  const double pipeline = report["warm_median_ms"]["pipeline"], box = report["warm_median_ms"]["box_count"];
  report["meets_targets_warm"] = pipeline <= kPipelineTargetMs && box <= kBoxCountTargetMs;
  return report;
}

}  // namespace rootdem::workflow
