#pragma once
// `rootdem bench-analysis`: times the image-analysis pipeline on a square photo (synthetic by
// default, or a given photo scaled to that size) against the targets of issue 5: the whole
// pipeline within 0.5 s and box counting within 50 ms on two cores.
#include "common/json.hpp"
#include <string>

namespace rootdem::workflow {

struct AnalysisBenchOptions {
  int threads = 0;    // OpenCV threads; 0 = OpenCV's default
  int size = 2048;    // image side, px (256-8192)
  int repeat = 5;     // warm runs after the cold one (1-100)
  std::string photo;  // empty: the synthetic photo
};

// Runs the benchmark; the figures as written to its JSON file: cold_ms and warm_median_ms per
// stage, meets_targets_warm. Throws InputError for options out of range.
nlohmann::json run_analysis_bench(const AnalysisBenchOptions& options);

}  // namespace rootdem::workflow
