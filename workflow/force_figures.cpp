#include "workflow/force_figures.hpp"

#include <cstdio>

#include "workflow/report_ensemble.hpp"
#include "common/atomic_file.hpp"
#include "common/plot_runner.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;
using nlohmann::json;

json write_force_figures(const fs::path& run_dir, const std::string& title, const fs::path& report_dir) {
  json figures = json::array();
  const fs::path data_dir = report_dir / "data" / "force_chains", fig = report_dir / "figures";
  json data = force_figure_data(run_dir, data_dir / "crops");
  if (data["panels"].empty()) return figures;
  data["title"] = title;
  json series = json::array();
  for (const auto& row : read_timeseries(run_dir / "timeseries.csv"))
    series.push_back({{"t_sim_s", row.t_sim_s}, {"t_exp_h", row.t_exp_h}, {"cap_reaction_N", row.cap_reaction_N},
                      {"tip_depth_mm", row.tip_depth_mm}});
  data["timeseries"] = series;
  fs::create_directories(fig);
  const fs::path json_path = data_dir / "force_chains.json";
  write_file_atomic(json_path, data.dump(1) + "\n");
  run_plot_script("report_force_strip.py", {json_path.string(), (fig / "force_chains_tip.png").string()});
  run_plot_script("report_chain_load.py", {json_path.string(), (fig / "cap_chain_load.png").string()});
  char scale[32];
  std::snprintf(scale, sizeof scale, "%g", data["force_scale_N"].get<double>());
  figures.push_back({{"file", "figures/force_chains_tip.png"},
                     {"caption", "Force chains around the root tip (" + title +
                                     "): every touching contact as a segment between the two centres, width and "
                                     "colour by its normal force (full width and top colour at the run's 99th "
                                     "percentile, " + std::string(scale) + " N), grains dark, the root cream on top; windows of " +
                                     std::to_string(int(kTipWindowWidthMm)) + " mm around the cap."}});
  figures.push_back({{"file", "figures/cap_chain_load.png"},
                     {"caption", "Root-cap reaction against time (timeseries.csv, mean over each sampling interval) "
                                 "beside the normalised load of the chain the cap pushes at the output times: the "
                                 "largest normal force of the cap's contacts over the mean soil–soil contact force "
                                 "within ±5 mm of the cap's height (Fakih et al. 2019's normalisation)."}});
  return figures;
}

}  // namespace rootdem::workflow
