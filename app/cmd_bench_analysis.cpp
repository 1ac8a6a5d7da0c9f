// `rootdem bench-analysis`: times the image-analysis pipeline on a 2048 x 2048 photo (synthetic
// by default, or a given photo scaled to that size) against the targets of issue 5: the whole
// pipeline within 0.5 s and box counting within 50 ms on two cores.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <sys/resource.h>
#include <thread>
#include <vector>

#include "analysis/analyze.hpp"
#include "analysis/box_dimension.hpp"
#include "analysis/image_io.hpp"
#include "analysis/segmentation.hpp"
#include "analysis/skeleton.hpp"
#include "analysis/skeleton_metrics.hpp"
#include "app/commands.hpp"
#include "workflow/memory_reuse.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/program_paths.hpp"

namespace rootdem::cli {

using namespace rootdem::workflow;

namespace {

namespace an = rootdem::analysis;
using Clock = std::chrono::steady_clock;

struct BenchArgs {
  int threads = 0;  // 0 = OpenCV's default
  int size = 2048;
  int repeat = 5;
  std::string photo;
  std::string out;
};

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

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// CPU time of the whole process (all threads, user + system), ms: less disturbed than wall time
// when other programs share the cores.
double process_cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1e3 * (u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-3 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

void run_bench(const BenchArgs& args) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  reuse_freed_memory();
  if (args.size < 256 || args.size > 8192)
    throw InputError("--size: " + std::to_string(args.size) + " given, allowed 256 to 8192 px");
  if (args.repeat < 1 || args.repeat > 100)
    throw InputError("--repeat: " + std::to_string(args.repeat) + " given, allowed 1 to 100");
  if (args.threads < 0 || args.threads > 256)
    throw InputError("--threads: " + std::to_string(args.threads) + " given, allowed 0 (default) to 256");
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
  std::map<std::string, std::vector<double>> times;
  double D = 0, length = 0;
  for (int run = 0; run <= args.repeat; ++run) {  // run 0 is the cold run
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
    D = box.fractal_dimension;
    length = metrics.length_px;
  }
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
  report["fractal_dimension"] = D;
  report["skeleton_length_px"] = length;
  for (const auto& [stage, v] : times) {
    report["cold_ms"][stage] = v.front();
    report["warm_median_ms"][stage] = median(std::vector<double>(v.begin() + 1, v.end()));
  }
  report["targets_ms"] = {{"pipeline", 500}, {"box_count", 50}};
  report["note"] = "pipeline_cpu is CPU time summed over threads; wall times include waiting for cores";
  {
    double load[3] = {0, 0, 0};
    if (getloadavg(load, 3) == 3) report["load_average_1min"] = load[0];
  }
  const double pipeline = report["warm_median_ms"]["pipeline"], box = report["warm_median_ms"]["box_count"];
  report["meets_targets_warm"] = pipeline <= 500 && box <= 50;
  std::cout << std::fixed << std::setprecision(1) << "bench-analysis " << args.size << "x" << args.size << " (" << source
            << ", " << cv::getNumThreads() << " threads, load average "
            << (report.contains("load_average_1min") ? report["load_average_1min"].get<double>() : 0.0) << ")\n";
  for (const auto& [stage, v] : times)
    std::cout << "  " << std::left << std::setw(22) << stage << " cold " << std::right << std::setw(8) << v.front()
              << " ms   warm median " << std::setw(8) << double(report["warm_median_ms"][stage]) << " ms\n";
  std::cout << "  targets: pipeline <= 500 ms, box count <= 50 ms (warm): "
            << (report["meets_targets_warm"].get<bool>() ? "met" : "missed") << "\n";
  if (!args.out.empty()) write_file_atomic(args.out, report.dump(2) + "\n");
}

}  // namespace

void add_bench_analysis_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand("bench-analysis", "Time the image-analysis pipeline on a 2048 x 2048 photo");
  sub->add_option("--size", args->size, "Image side in px");
  sub->add_option("--threads", args->threads, "OpenCV threads (1 = one core; 0 = default)");
  sub->add_option("--repeat", args->repeat, "Warm runs after the first (cold) one");
  sub->add_option("--photo", args->photo, "A photo to scale to --size instead of the synthetic one");
  sub->add_option("--out", args->out, "JSON file for the timings");
  sub->callback([args]() { run_bench(*args); });
}

}  // namespace rootdem::cli
