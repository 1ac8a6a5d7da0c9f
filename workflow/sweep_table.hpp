#pragma once
// DIR/sweep.csv: one row per run of the plan, in plan order, with its parameters, seed, status and
// the headline results of its summary.json.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "workflow/sweep_plan.hpp"

namespace rootdem::workflow {

enum class RunState { Pending, Done, Failed };

// The state of one run directory (summary.json with status ok/stalled = done, failed = failed).
RunState run_state(const std::filesystem::path& run_dir, std::string* message = nullptr);

void write_sweep_table(const SweepPlan& plan, const std::filesystem::path& out);

// sweep.csv read back: its column names in order and every row's cells by column name (quoted
// cells unquoted). Throws InputError for a missing file or a row with more cells than the header.
struct SweepTable {
  std::vector<std::string> columns;
  std::vector<std::map<std::string, std::string>> rows;
};
SweepTable read_sweep_table(const std::filesystem::path& csv);

}  // namespace rootdem::workflow
