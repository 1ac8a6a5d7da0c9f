#pragma once
// The files of a run directory (DESIGN.md §4): time series, final root as CSV and RSML, and the
// one reader of the time series (by column name).
#include <filesystem>
#include <vector>

#include "sim/simulation.hpp"

namespace rootdem::workflow {

void write_timeseries_csv(const std::filesystem::path& path, const std::vector<TimeseriesRow>& rows);

// The columns of timeseries.csv the report and the studies read back.
struct TimeseriesSample {
  double t_sim_s = 0, t_exp_h = 0, root_length_mm = 0, tip_depth_mm = 0, cap_reaction_N = 0;
};
// Reads timeseries.csv by column name (an empty cell reads as 0, a short row is skipped); throws
// InputError when a column is missing. No file, or an empty one, gives no rows.
std::vector<TimeseriesSample> read_timeseries(const std::filesystem::path& csv);
void write_root_csv(const std::filesystem::path& path, const Snapshot& snap);
// RSML 1.0 (one plant, one root): x to the right of the left wall and y downward from the top of
// the box, in mm, with the element diameters as a function along the polyline.
void write_root_rsml(const std::filesystem::path& path, const Snapshot& snap, const std::string& scene_name);

}  // namespace rootdem::workflow
