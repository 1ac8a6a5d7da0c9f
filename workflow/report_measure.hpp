#pragma once
// Every finished root of a case measured from its run directory: the final snapshot's exact mask
// and its straight counterpart box-counted (whole root and, layered, each part), the layer
// windows, the cap-reaction trend, where it stalled, and the photo pipeline against the exact mask
// on its photo-like frame. One function per run, so the checks see plain numbers (RootRun).
#include <filesystem>
#include "common/json.hpp"
#include <optional>
#include <string>
#include <vector>

#include "workflow/report_ensemble.hpp"
#include "workflow/report_figures.hpp"
#include "workflow/report_penetrometer.hpp"
#include "workflow/root_checks.hpp"
#include "workflow/root_measure.hpp"

namespace rootdem::workflow {

// A root part counts towards its layer's D only when at least this long: a root that just crosses
// the interface leaves a few millimetres whose box counts say nothing about its shape (seen: a
// 6.8 mm bottom part with D = 0.90 where 40 mm parts gave 0.99–1.02).
inline constexpr double kMinLayerPartLength_mm = 20.0;

struct MeasuredRun {
  RootRun checks;                 // what the checks read
  RootAdvance advance;            // what the stall prediction reads
  nlohmann::json row;             // report.json ensembles.<case>.runs[k]
  std::optional<FigureRun> figure;
  std::optional<double> pipeline_difference;  // photo pipeline D − exact mask D (consistency check)
  bool pipeline_found_root = true;
};

// `prescribed_elements`: the initial chain (root.initial_elements), left out of the layer windows.
MeasuredRun measure_run(const EnsembleRun& run, const std::string& case_name, const std::filesystem::path& report_dir,
                        std::size_t prescribed_elements, double stall_window_s, double min_growth_mm, RendererPool& pool);

// The meander check's reference: the uniform case's finished roots, their layer windows taken at
// the layered case's mean interface depth below the surface (a depth, not a soil change).
void attach_uniform_reference(RootCase& layered, const RootCase& uniform, const std::vector<FigureRun>& uniform_runs,
                              std::size_t prescribed_elements);

// Tip depth at t_sim = t from the time series; none when the run did not grow that long.
std::optional<double> tip_depth_at(const std::vector<TimeseriesSample>& rows, double t);

}  // namespace rootdem::workflow
