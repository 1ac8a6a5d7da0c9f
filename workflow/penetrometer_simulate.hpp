#pragma once
// `rootdem simulate` for a penetrometer scene: the bed, the probe's run, and its files in the run
// directory — scene.toml, penetration.csv (sim/penetrometer_io.hpp) and summary.json (status,
// the probe, the depth reached, the tip resistance's depth trend, timings).
#include <filesystem>
#include <string>

#include "workflow/simulate_run.hpp"
#include "sim/scene.hpp"
#include "sim/stability.hpp"

namespace rootdem::workflow {

// `scene_toml` is the effective scene text (overrides applied) kept beside the results.
void run_penetrometer_simulate(const SimulateArgs& args, const SceneDef& scene, const std::string& scene_toml,
                               const StabilityReport& stability);

}  // namespace rootdem::workflow
