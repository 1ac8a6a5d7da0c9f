#pragma once
// Wall time since a moment, for benchmarks' per-stage timings.
#include <chrono>

namespace rootdem::workflow {

inline double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace rootdem::workflow
