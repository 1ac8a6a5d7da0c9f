#pragma once
// What `simulate` does at each of the scene's output times: keep the snapshot (for `rootdem
// render`) and, unless rendering is off, draw the photo view and the root mask into RUN/frames/.
// The GL context is made on the first frame, so runs without frames never touch OSMesa.
#include <filesystem>
#include <memory>
#include <optional>

#include "render/frame_files.hpp"
#include "render/frame_renderer.hpp"
#include "sim/snapshot.hpp"

namespace rootdem::workflow {

class RunFrames {
 public:
  RunFrames(std::filesystem::path run_dir, bool render, double scale_px_per_mm);
  void write(const Snapshot& snap);
  double mean_render_ms() const { return frames_ ? render_ms_ / double(frames_) : 0.0; }
  double mean_encode_ms() const { return frames_ ? encode_ms_ / double(frames_) : 0.0; }
  // Output times drawn over the whole run, a resumed run's earlier ones included (this process's
  // count alone made a resumed run's summary differ from an uninterrupted one).
  std::size_t frames() const;
  // The root of a snapshot measured like an experiment's: its exact mask rendered at the analysis
  // scale, thinned and box-counted (the same analysis code that measures photographs).
  struct RootMeasure {
    bool measured = false;
    double fractal_dimension = 0, ci95_low = 0, ci95_high = 0, r_squared = 0;
    double skeleton_length_mm = 0;
    double scale_px_per_mm = 0;
    std::string status;
  };
  RootMeasure measure_root(const Snapshot& snap, double scale_px_per_mm);

 private:
  render::FrameRenderer& renderer();
  std::filesystem::path dir_;
  bool render_;
  double scale_;
  std::unique_ptr<render::FrameRenderer> renderer_;
  std::unique_ptr<render::FrameRenderer> analysis_renderer_;
  std::unique_ptr<render::FrameWriter> writer_;
  double render_ms_ = 0, encode_ms_ = 0;
  std::size_t frames_ = 0;
};

}  // namespace rootdem::workflow
