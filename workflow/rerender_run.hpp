#pragma once
// `rootdem render`: re-renders a finished run's saved snapshots (RUN/snapshots/*.snap) into
// frames, so figures can be redone at another scale or view without re-simulating.
#include <functional>
#include "common/json.hpp"
#include <optional>
#include <string>

#include "render/force_view.hpp"

namespace rootdem::workflow {

struct RerenderOptions {
  std::string run_dir;
  std::string out_dir;
  double scale_px_per_mm = 10;
  double margin_mm = 0;
  std::string view = "both";  // photo, mask, both or forces
  bool frame = false;         // soil-box outline on the photo view
  bool scale_bar = false;
  bool movie = false;  // also growth.mp4 from the frames
  double fps = 4;
  std::optional<double> force_scale_N;  // default: the run's 99th percentile, rounded up
  double force_width_mm = render::ForceViewOptions{}.max_width_mm;
  std::string colour_map = "viridis";
};

// Called after each frame is written: its name, render and PNG-encode times.
using FrameWritten = std::function<void(const std::string& stem, double render_ms, double encode_ms)>;

// Checks every option and every snapshot before the first frame is written (InputError: the
// output folder is then untouched), writes the frames, the movie and render.json into out_dir, and
// returns render.json's content.
nlohmann::json rerender_run(const RerenderOptions& options, const FrameWritten& on_frame);

}  // namespace rootdem::workflow
