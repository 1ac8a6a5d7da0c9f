#pragma once
// The per-image JSON of `rootdem analyze` (DESIGN.md section 4). Numbers that do not exist are
// null, never NaN; lengths in px always, in mm only with a scale, and "units" says which.
#include <filesystem>
#include "common/json.hpp"

#include "analysis/analyze.hpp"

namespace rootdem::analysis {

nlohmann::json measurement_to_json(const Measurement& m);

// Writes measurement_to_json(m) to `path` atomically (temporary file, then rename).
void write_measurement_json(const std::filesystem::path& path, const Measurement& m);

}  // namespace rootdem::analysis
