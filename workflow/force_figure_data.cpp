#include "workflow/force_figures.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "render/force_view.hpp"
#include "render/frame_renderer.hpp"
#include "sim/chain_load.hpp"
#include "sim/snapshot_io.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Indices of up to `n` snapshots spread evenly over the run's time, the last one included.
std::vector<std::size_t> spread(const std::vector<double>& times, int n) {
  std::vector<std::size_t> out;
  if (times.empty()) return out;
  const double end = times.back();
  for (int k = 1; k <= n; ++k) {
    const double want = end * k / n;
    std::size_t best = 0;
    for (std::size_t i = 0; i < times.size(); ++i)
      if (std::fabs(times[i] - want) < std::fabs(times[best] - want)) best = i;
    if (out.empty() || out.back() != best) out.push_back(best);
  }
  return out;
}

}  // namespace

json force_figure_data(const fs::path& run_dir, const fs::path& crops_dir) {
  json data = {{"panels", json::array()}, {"chain_load", json::array()}};
  std::vector<fs::path> paths;
  try {
    paths = list_snapshots(run_dir);
  } catch (const InputError&) {
    return data;
  }
  std::vector<double> times;
  std::vector<float> forces;
  std::vector<fs::path> usable;
  for (const auto& p : paths) {
    const Snapshot s = load_snapshot(p);
    if (!s.has_mechanics() || s.root_chain.empty()) continue;
    usable.push_back(p);
    times.push_back(s.t_sim_s);
    for (const auto& c : s.contacts) forces.push_back(c.normal_N);
    const CapChainLoad l = cap_chain_load(s);
    json row = {{"t_sim_s", s.t_sim_s},          {"t_exp_h", s.t_exp_h},
                {"cap_depth_mm", l.cap_depth_mm}, {"cap_contacts", l.cap_contacts},
                {"band_contacts", l.band_contacts}, {"valid", l.valid}};
    if (l.valid) {
      row["cap_max_normal_N"] = l.cap_max_normal_N;
      row["band_mean_normal_N"] = l.band_mean_normal_N;
      row["normalised_load"] = l.normalised_load;
    }
    data["chain_load"].push_back(row);
  }
  data["band_half_height_mm"] = kChainLoadBandHalfHeightMm;
  if (usable.empty()) return data;

  render::ForceViewOptions fo;
  fo.force_scale_N = render::force_scale_for(std::move(forces));
  fo.colour_bar = false;  // matplotlib draws the colour bar beside the strip
  render::RenderOptions ro;
  ro.scale_px_per_mm = kTipStripScalePxPerMm;
  render::FrameRenderer renderer(ro);
  fs::create_directories(crops_dir);
  cv::Mat image;
  for (std::size_t i : spread(times, kTipStripPanels)) {
    const Snapshot s = load_snapshot(usable[i]);
    renderer.forces(s, fo, image);
    const render::ImageGeometry g = renderer.geometry(s);
    const SnapshotDisk& cap = s.disks[s.root_chain.back()];
    // The window around the cap, kept inside the box.
    const double x0 = std::clamp(cap.x_mm - kTipWindowWidthMm / 2, 0.0, std::max(0.0, s.box_width_mm - kTipWindowWidthMm));
    const double y1 = std::clamp(cap.y_mm + kTipWindowHeightMm / 2, std::min(kTipWindowHeightMm, s.box_height_mm), s.box_height_mm);
    const double x1 = std::min(s.box_width_mm, x0 + kTipWindowWidthMm), y0 = std::max(0.0, y1 - kTipWindowHeightMm);
    const cv::Rect crop = cv::Rect(cv::Point(int(std::lround(g.x_px(x0))), int(std::lround(g.y_px(y1)))),
                                   cv::Point(int(std::lround(g.x_px(x1))), int(std::lround(g.y_px(y0))))) &
                          cv::Rect(0, 0, image.cols, image.rows);
    const fs::path png = crops_dir / (snapshot_stem(s) + "_tip.png");
    std::vector<std::uint8_t> bytes;
    cv::imencode(".png", image(crop), bytes);
    write_file_atomic(png, std::string(bytes.begin(), bytes.end()));
    data["panels"].push_back({{"png", fs::absolute(png).string()}, {"t_sim_s", s.t_sim_s}, {"t_exp_h", s.t_exp_h},
                              {"x0_mm", x0}, {"x1_mm", x1}, {"y0_mm", y0}, {"y1_mm", y1},
                              {"surface_y_mm", s.surface_y_mm}, {"cap_x_mm", cap.x_mm}, {"cap_y_mm", cap.y_mm}});
  }
  data["force_scale_N"] = fo.force_scale_N;
  data["max_width_mm"] = fo.max_width_mm;
  data["colour_map"] = "viridis";
  return data;
}

}  // namespace rootdem::workflow
