#include "workflow/root_measure.hpp"

#include <algorithm>

#include "workflow/root_geometry.hpp"
#include "common/error.hpp"
#include "render/image_geometry.hpp"
#include "sim/scene_toml.hpp"
#include "sim/snapshot_io.hpp"

namespace rootdem::workflow {

namespace an = rootdem::analysis;

Snapshot final_snapshot(const std::filesystem::path& run_dir) {
  const auto snaps = list_snapshots(run_dir);
  if (snaps.empty()) throw InputError(run_dir.string() + ": no snapshots/*.snap (was the run finished?)");
  return load_snapshot(snaps.back());
}

RunImaging run_imaging(const std::filesystem::path& run_dir) {
  RunImaging r;
  const std::filesystem::path scene = run_dir / "scene.toml";
  if (!std::filesystem::is_regular_file(scene)) return r;
  const SceneDef s = load_scene(scene);
  r.frame_scale_px_per_mm = s.output.scale_px_per_mm;
  r.analysis_scale_px_per_mm = s.output.analysis_scale_px_per_mm;
  if (!s.root.zone_diameters_m.empty()) r.root_diameter_mm = s.root.zone_diameters_m.back() * 1e3;
  return r;
}

render::FrameRenderer& RendererPool::at(double scale) {
  for (auto& [s, r] : renderers_)
    if (s == scale) return *r;
  render::RenderOptions opt;
  opt.scale_px_per_mm = scale;
  renderers_.emplace_back(scale, std::make_unique<render::FrameRenderer>(opt));
  return *renderers_.back().second;
}

std::string RendererPool::gl_description() { return at(4.0).gl_description(); }

an::AnalysisOptions mask_options(double scale) {
  an::AnalysisOptions o;
  o.input = an::InputKind::mask;
  o.skeletonize = true;
  o.px_per_mm = scale;
  return o;
}

an::AnalysisOptions photo_options(double scale, double root_diameter_mm) {
  an::AnalysisOptions o;
  o.input = an::InputKind::photo;
  o.px_per_mm = scale;
  o.segmentation.max_root_width_px = 1.5 * root_diameter_mm * scale;
  return o;
}

RootDimensions measure_root(const Snapshot& snap, double scale, RendererPool& pool) {
  RootDimensions d;
  d.scale_px_per_mm = scale;
  render::FrameRenderer& r = pool.at(scale);
  const cv::Mat mask = r.mask(snap);
  const an::AnalysisOptions o = mask_options(scale);
  d.whole = an::analyze_pixels(mask, o);
  d.line = an::analyze_pixels(r.mask(straight_counterpart(snap)), o);
  if (snap.interface_y_mm) {
    const render::ImageGeometry g = r.geometry(snap);
    const int row = std::clamp(static_cast<int>(g.y_px(*snap.interface_y_mm)), 0, mask.rows);
    if (row > 0) d.top = an::analyze_pixels(mask.rowRange(0, row).clone(), o);
    if (row < mask.rows) d.bottom = an::analyze_pixels(mask.rowRange(row, mask.rows).clone(), o);
  }
  return d;
}

PipelineComparison photo_and_mask(const Snapshot& snap, const RunImaging& im, RendererPool& pool) {
  const double scale = im.frame_scale_px_per_mm;
  render::FrameRenderer& r = pool.at(scale);
  return {an::analyze_pixels(r.photo(snap), photo_options(scale, im.root_diameter_mm)),
          an::analyze_pixels(r.mask(snap), mask_options(scale))};
}

}  // namespace rootdem::workflow
