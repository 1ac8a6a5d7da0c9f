#include "workflow/run_frames.hpp"

#include "analysis/analyze.hpp"
#include "sim/snapshot_io.hpp"

namespace rootdem::workflow {

RunFrames::RunFrames(std::filesystem::path run_dir, bool render, double scale)
    : dir_(std::move(run_dir)), render_(render), scale_(scale) {}

render::FrameRenderer& RunFrames::renderer() {
  if (!renderer_) {
    render::RenderOptions opt;
    opt.scale_px_per_mm = scale_;
    renderer_ = std::make_unique<render::FrameRenderer>(opt);
  }
  return *renderer_;
}

void RunFrames::write(const Snapshot& snap) {
  save_snapshot(snap, dir_ / "snapshots" / (render::frame_stem(snap) + ".snap"));
  if (!render_) return;
  if (!writer_) writer_ = std::make_unique<render::FrameWriter>(renderer(), dir_ / "frames");
  const render::FrameFiles files = writer_->write(snap);
  render_ms_ += files.render_ms;
  encode_ms_ += files.encode_ms + files.write_ms;
  ++frames_;
}

std::size_t RunFrames::frames() const {
  if (!render_) return 0;
  std::size_t n = 0;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir_ / "snapshots", ec), end; !ec && it != end; it.increment(ec))
    n += it->path().extension() == ".snap";
  return n;
}

RunFrames::RootMeasure RunFrames::measure_root(const Snapshot& snap, double scale) {
  RootMeasure m;
  m.scale_px_per_mm = scale;
  if (snap.root_chain.empty()) {
    m.status = "no root";
    return m;
  }
  if (!analysis_renderer_ || analysis_renderer_->options().scale_px_per_mm != scale) {
    render::RenderOptions opt;
    opt.scale_px_per_mm = scale;
    analysis_renderer_ = std::make_unique<render::FrameRenderer>(opt);
  }
  analysis::AnalysisOptions options;
  options.input = analysis::InputKind::mask;
  options.skeletonize = true;
  options.px_per_mm = scale;
  const analysis::Analysis a = analysis::analyze_pixels(analysis_renderer_->mask(snap), options);
  const auto& box = a.measurement.box;
  m.measured = box.has_estimate;
  m.fractal_dimension = box.fractal_dimension;
  m.ci95_low = box.ci95_low;
  m.ci95_high = box.ci95_high;
  m.r_squared = box.r_squared;
  m.skeleton_length_mm = a.measurement.length_px / scale;
  m.status = a.measurement.status;
  return m;
}

}  // namespace rootdem::workflow
