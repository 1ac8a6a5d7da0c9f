#pragma once
// The files of a run directory (DESIGN.md §4): time series, final root as CSV and RSML.
#include <filesystem>
#include <vector>

#include "sim/simulation.hpp"

namespace rootdem::workflow {

void write_timeseries_csv(const std::filesystem::path& path, const std::vector<TimeseriesRow>& rows);
void write_root_csv(const std::filesystem::path& path, const Snapshot& snap);
// RSML 1.0 (one plant, one root): x to the right of the left wall and y downward from the top of
// the box, in mm, with the element diameters as a function along the polyline.
void write_root_rsml(const std::filesystem::path& path, const Snapshot& snap, const std::string& scene_name);

}  // namespace rootdem::workflow
