#pragma once
// summary.json of a run (DESIGN.md §4): the headline results, the cost, and how they were made.
#include <chrono>
#include <filesystem>
#include "common/json.hpp"
#include <optional>
#include <string>

#include "workflow/run_frames.hpp"
#include "sim/simulation.hpp"
#include "sim/stability.hpp"

namespace rootdem::workflow {

struct RunStatus {
  std::string status = "ok";  // ok | stalled | failed
  std::string message;
};

// The run's status as simulate ends it: "stalled" when the root stopped (a result, like "ok").
RunStatus finished_status(const Simulation& sim);

// A status that counts as a finished run with results: "ok", or "stalled" (the root stopped
// growing, which is what it measured).
bool is_finished(const std::string& status);

// DIR/summary.json, or nothing when it is missing or not JSON (a run that has not ended).
std::optional<nlohmann::json> read_summary(const std::filesystem::path& run_dir);

void write_summary(const std::filesystem::path& run_dir, const Simulation& sim, const StabilityReport& stability,
                   RunFrames& frames, const RunStatus& status, std::chrono::steady_clock::duration wall);

}  // namespace rootdem::workflow
