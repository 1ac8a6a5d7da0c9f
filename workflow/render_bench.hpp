#pragma once
// `rootdem bench-render`: times drawing and reading back the paper-sized bed (28,258 soil disks
// plus a growing root) over many frames, PNG encoding apart, and watches resident memory for growth.
#include "common/json.hpp"
#include <string>

namespace rootdem::workflow {

struct RenderBenchOptions {
  int frames = 300;          // measured frames (photo + mask each), 1-100000
  int warmup_frames = 5;     // drawn before measuring, 0-1000
  int encode_frames = 5;     // measured frames whose PNG encoding is also timed, 0-100000
  double scale_px_per_mm = 10;
  std::string snapshot;          // a .snap to draw instead of the synthetic bed
  std::string save_frames_dir;   // also save the first measured frame's PNGs here
  bool force_quads = false;      // disks as two-triangle quads instead of point sprites
  std::string llvmpipe_threads;  // the process's LP_NUM_THREADS setting, for the record
};

// Throws InputError (one line naming the option and the allowed range) for counts out of range.
void validate(const RenderBenchOptions& options);

// Runs the benchmark; the figures as written to its JSON file (`*_ms`, `*_mb`: {mean, median,
// p95, min, max}).
nlohmann::json run_render_bench(const RenderBenchOptions& options);

}  // namespace rootdem::workflow
