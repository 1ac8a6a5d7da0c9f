#pragma once
// summary.json of a run (DESIGN.md §4): the headline results, the cost, and how they were made.
#include <chrono>
#include <filesystem>
#include <string>

#include "workflow/run_frames.hpp"
#include "sim/simulation.hpp"
#include "sim/stability.hpp"

namespace rootdem::workflow {

struct RunStatus {
  std::string status = "ok";  // ok | stalled | failed
  std::string message;
};

void write_summary(const std::filesystem::path& run_dir, const Simulation& sim, const StabilityReport& stability,
                   RunFrames& frames, const RunStatus& status, std::chrono::steady_clock::duration wall);

}  // namespace rootdem::workflow
