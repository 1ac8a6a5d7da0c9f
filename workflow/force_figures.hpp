#pragma once
// The report's force-chain figures, from one finished run (its snapshots and timeseries.csv):
//  – figures/force_chains_tip.png: a Fig. 9-style strip of the force chains in a window around the
//    root tip at five output times (render/force_view.hpp, one force scale for all panels);
//  – figures/cap_chain_load.png: the cap reaction (timeseries.csv) against time beside the
//    normalised load of the chain the cap pushes (sim/chain_load.hpp, Fakih et al. 2019) at the
//    snapshot times.
// Data go to DIR/data/force_chains/ (PNG crops, JSON) and figures are drawn by plot/report_*.py.
#include <filesystem>
#include "common/json.hpp"
#include <string>

namespace rootdem::workflow {

inline constexpr double kTipWindowWidthMm = 40;
inline constexpr double kTipWindowHeightMm = 40;
inline constexpr double kTipStripScalePxPerMm = 10;
inline constexpr int kTipStripPanels = 5;

// Returns [{file, caption}] relative to `report_dir` (empty, with nothing written, when the run has
// no snapshots with mechanics or no root).
nlohmann::json write_force_figures(const std::filesystem::path& run_dir, const std::string& title,
                                   const std::filesystem::path& report_dir);

// The data of both figures without drawing them (for tests and other front ends): the chosen
// panels with their crop windows, and the chain load of every snapshot.
nlohmann::json force_figure_data(const std::filesystem::path& run_dir, const std::filesystem::path& crops_dir);

}  // namespace rootdem::workflow
