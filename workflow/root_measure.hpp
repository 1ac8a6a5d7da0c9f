#pragma once
// The simulated root measured the way a photographed one is: its final snapshot rendered
// (exact mask, or the photo-like view through the photo pipeline) and box-counted by the analysis
// library. In a layered soil the mask is cut at the interface and each part counted on its own
// (the paper's "top portion" and "bottom portion", Fig. 11).
#include <filesystem>
#include <memory>
#include <optional>

#include "analysis/analyze.hpp"
#include "render/frame_renderer.hpp"
#include "sim/snapshot.hpp"

namespace rootdem::workflow {

// The run's last saved snapshot (RUN/snapshots/); throws InputError when there is none.
Snapshot final_snapshot(const std::filesystem::path& run_dir);

// How a run's frames were drawn (its scene.toml, overrides included): the photo-like frames'
// scale, the scale of the mask D is measured at, and the mature root's diameter.
struct RunImaging {
  double frame_scale_px_per_mm = 4.0;
  double analysis_scale_px_per_mm = 10.0;
  double root_diameter_mm = 2.0;
};
RunImaging run_imaging(const std::filesystem::path& run_dir);

// Renderers by scale, made on first use (one GL context each), so a report draws every run's
// masks with a handful of contexts.
class RendererPool {
 public:
  render::FrameRenderer& at(double scale_px_per_mm);
  std::string gl_description();

 private:
  std::vector<std::pair<double, std::unique_ptr<render::FrameRenderer>>> renderers_;
};

struct RootDimensions {
  analysis::Analysis whole;
  // The root's straight counterpart (root_geometry.hpp) through the same render, mask, thinning
  // and box count: the paired reference of the "not a line" check.
  analysis::Analysis line;
  std::optional<analysis::Analysis> top, bottom;  // layered soils, parts above / below the interface
  double scale_px_per_mm = 0;
};

RootDimensions measure_root(const Snapshot& snap, double scale_px_per_mm, RendererPool& pool);

// The same root through both pipelines at one scale: the photo-like frame segmented, thinned and
// box-counted as a photograph would be, and the exact mask thinned and box-counted.
struct PipelineComparison {
  analysis::Analysis photo, mask;
};
// The photo pipeline is told the widest root to expect (1.5 mature diameters), as a user would
// give --max-root-width for a photograph of known scale.
PipelineComparison photo_and_mask(const Snapshot& snap, const RunImaging& imaging, RendererPool& pool);

// Options of the two pipelines for frames rendered at `scale_px_per_mm`.
analysis::AnalysisOptions mask_options(double scale_px_per_mm);
analysis::AnalysisOptions photo_options(double scale_px_per_mm, double root_diameter_mm);

}  // namespace rootdem::workflow
