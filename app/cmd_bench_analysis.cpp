// `rootdem bench-analysis`: times the image-analysis pipeline on a 2048 x 2048 photo against the
// targets it reports (workflow/analysis_bench.cpp).
#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>
#include <opencv2/core/utils/logger.hpp>

#include "app/commands.hpp"
#include "common/atomic_file.hpp"
#include "workflow/analysis_bench.hpp"

namespace rootdem::cli {

namespace {

void print_summary(const nlohmann::json& report) {
  std::cout << std::fixed << std::setprecision(1) << "bench-analysis " << report["size_px"].get<int>() << "x"
            << report["size_px"].get<int>() << " (" << report["source"].get<std::string>() << ", "
            << report["opencv_threads"].get<int>() << " threads, load average " << report.value("load_average_1min", 0.0) << ")\n";
  for (const auto& [stage, cold] : report["cold_ms"].items())
    std::cout << "  " << std::left << std::setw(22) << stage << " cold " << std::right << std::setw(8) << cold.get<double>()
              << " ms   warm median " << std::setw(8) << report["warm_median_ms"][stage].get<double>() << " ms\n";
  std::cout << std::setprecision(0) << "  targets: pipeline <= " << report["targets_ms"]["pipeline"].get<double>()
            << " ms, box count <= " << report["targets_ms"]["box_count"].get<double>() << " ms (warm): "
            << (report["meets_targets_warm"].get<bool>() ? "met" : "missed") << "\n";
}

}  // namespace

void add_bench_analysis_command(CLI::App& app) {
  auto args = std::make_shared<workflow::AnalysisBenchOptions>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("bench-analysis", "Time the image-analysis pipeline on a 2048 x 2048 photo");
  sub->add_option("--size", args->size, "Image side in px");
  sub->add_option("--threads", args->threads, "OpenCV threads (1 = one core; 0 = default)");
  sub->add_option("--repeat", args->repeat, "Warm runs after the first (cold) one");
  sub->add_option("--photo", args->photo, "A photo to scale to --size instead of the synthetic one");
  sub->add_option("--out", *out, "JSON file for the timings");
  sub->callback([args, out]() {
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
    const nlohmann::json report = workflow::run_analysis_bench(*args);
    print_summary(report);
    if (!out->empty()) write_file_atomic(*out, report.dump(2) + "\n");
  });
}

}  // namespace rootdem::cli
