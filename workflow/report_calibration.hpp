#pragma once
// The scene's calibration table in the report: each entry's quantity, read from every finished
// run (at its time from timeseries.csv, or from summary.json), shown as a calibrated check — its
// ensemble mean and 95 % interval beside the target the constant was tuned to, never a verdict.
#include <set>
#include <string>
#include <vector>

#include "workflow/report_checks.hpp"
#include "workflow/report_ensemble.hpp"
#include "sim/scene_controls.hpp"

namespace rootdem::workflow {

// The quantity of one finished run, or none when the run does not have it (grew for less than
// at_t_sim_s, or the summary has no such number).
std::optional<double> calibrated_quantity(const EnsembleRun& run, const CalibrationDef& entry);

// "uniform_calibrated_tip_depth_mm_at_0.20s" …
std::string calibrated_check_name(const std::string& case_name, const CalibrationDef& entry);

// One calibrated check per entry; a case not run lists its entries as not requested.
void add_calibrated_checks(CheckList& checks, const std::string& case_name, bool requested,
                           const std::vector<CalibrationDef>& table, const std::vector<EnsembleRun>& runs);

// The quantities a table names (validation checks on them are shown as calibrated).
std::set<std::string> calibrated_quantities(const std::vector<CalibrationDef>& table);

}  // namespace rootdem::workflow
