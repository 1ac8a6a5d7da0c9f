#pragma once
// The report's figures: C++ writes each figure's data as JSON into DIR/data/, then a plot script
// (plot/report_*.py) draws DIR/figures/<name>.png with matplotlib.
#include <filesystem>
#include "common/json.hpp"
#include <string>
#include <vector>

#include "workflow/report_ensemble.hpp"
#include "sim/snapshot.hpp"

namespace rootdem::workflow {

struct FigureRun {
  std::string case_name;
  std::uint64_t seed = 0;
  std::filesystem::path dir;
  std::vector<TimeseriesSample> timeseries;
  std::filesystem::path measurement_json;  // box count of the final root's mask (analysis JSON)
  Snapshot final_snapshot;
};

// Draws the frame strips (Figs. 9 and 11), growth curves, cap reaction against depth (Fig. 10) and
// the log-log box counts; returns [{file, caption}] with paths relative to `report_dir`.
nlohmann::json write_report_figures(const std::vector<FigureRun>& runs, const std::filesystem::path& report_dir);

// The penetrometer figure beside Fig. 10: each probe's tip resistance against depth (ensemble mean,
// 95 % band), the roots' cap reaction on the same axes, the growth spring's largest push and the
// predicted stall depth; pressures F / (D × thickness); tip against shaft. `study` is report.json's
// "penetrometer" section. Returns [{file, caption}].
nlohmann::json write_penetrometer_figure(const nlohmann::json& study, const std::vector<FigureRun>& roots,
                                         const std::filesystem::path& report_dir);

// PNGs and the headline numbers of stability.json / speed_accuracy.json in a `rootdem study`
// folder; the PNGs are copied to DIR/studies/ so the report stays self-contained.
nlohmann::json gather_studies(const std::filesystem::path& studies_dir, const std::filesystem::path& report_dir);

}  // namespace rootdem::workflow
