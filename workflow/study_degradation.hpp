#pragma once
// The analysis half of `rootdem study stability`: exact fractals and a rendered root, drawn as
// photographs (light root on a darker background), degraded step by step (analysis/degrade.hpp)
// and measured by the photo pipeline. For every case it records which stage failed first —
// segmentation (overlap with the true mask), thinning (skeleton length), box counting (|ΔD| against
// the clean image) — and whether `status` said "unreliable" before |ΔD| passed 0.05.
#include <filesystem>
#include "common/json.hpp"

namespace rootdem::workflow {

// Writes degradation.csv and the chart into `out`; returns the summary for stability.json.
nlohmann::json run_degradation_study(const std::filesystem::path& out, bool quick);

}  // namespace rootdem::workflow
