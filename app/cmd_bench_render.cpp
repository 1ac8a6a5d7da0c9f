// rootdem bench-render: times off-screen drawing of the paper-sized bed (workflow/render_bench.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include "common/json.hpp"

#include "app/commands.hpp"
#include "app/render_threads.hpp"
#include "common/atomic_file.hpp"
#include "workflow/render_bench.hpp"

namespace rootdem::cli {

namespace {

double stat(const nlohmann::json& j, const char* series, const char* which) { return j[series][which].get<double>(); }

void print_summary(const nlohmann::json& j, const workflow::RenderBenchOptions& a) {
  std::printf("render bench: %zu soil + %zu root disks, %d x %d px at %g px/mm, %d frames (%s)\n",
              j["soil_disks"].get<std::size_t>(), j["root_disks"].get<std::size_t>(), j["width_px"].get<int>(),
              j["height_px"].get<int>(), a.scale_px_per_mm, a.frames, j["gl"].get<std::string>().c_str());
  std::printf("  photo draw+readback ms: median %.1f  mean %.1f  p95 %.1f  max %.1f  (draw %.1f, readback %.1f)\n",
              stat(j, "photo_ms", "median"), stat(j, "photo_ms", "mean"), stat(j, "photo_ms", "p95"),
              stat(j, "photo_ms", "max"), stat(j, "photo_draw_ms", "median"), stat(j, "photo_readback_ms", "median"));
  std::printf("  photo CPU ms (all threads): median %.1f\n", stat(j, "photo_cpu_ms", "median"));
  std::printf("  mask  draw+readback ms: median %.1f  mean %.1f  p95 %.1f  max %.1f\n", stat(j, "mask_ms", "median"),
              stat(j, "mask_ms", "mean"), stat(j, "mask_ms", "p95"), stat(j, "mask_ms", "max"));
  if (j.contains("forces_ms"))
    std::printf("  forces draw+readback ms (%zu contacts): median %.1f  mean %.1f  p95 %.1f  max %.1f  (draw %.1f); CPU %.1f\n",
                j["contacts"].get<std::size_t>(), stat(j, "forces_ms", "median"), stat(j, "forces_ms", "mean"),
                stat(j, "forces_ms", "p95"), stat(j, "forces_ms", "max"), stat(j, "forces_draw_ms", "median"),
                stat(j, "forces_cpu_ms", "median"));
  if (a.encode_frames > 0)
    std::printf("  PNG encode ms (level %d): photo %.1f (%.2f MB), mask %.1f (%.3f MB)\n", j["png_compression_level"].get<int>(),
                stat(j, "photo_png_encode_ms", "median"), stat(j, "photo_png_mb", "median"),
                stat(j, "mask_png_encode_ms", "median"), stat(j, "mask_png_mb", "median"));
  std::printf("  RSS MB: start %.1f, first measured frame %.1f, end %.1f, peak %.1f, growth %.1f over %d frames\n",
              j["rss_start_mb"].get<double>(), j["rss_first_measured_mb"].get<double>(), j["rss_end_mb"].get<double>(),
              j["rss_peak_mb"].get<double>(), j["rss_growth_mb"].get<double>(), a.frames);
}

}  // namespace

void add_bench_render_command(CLI::App& app) {
  auto args = std::make_shared<workflow::RenderBenchOptions>();
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("bench-render", "Time off-screen rendering of the paper-sized bed (2000 x 2500 px at 10 px/mm)");
  cmd->add_option("--frames", args->frames, "Measured frames (photo + mask each)")->capture_default_str();
  cmd->add_option("--warmup-frames", args->warmup_frames, "Frames rendered before measuring")->capture_default_str();
  cmd->add_option("--encode-frames", args->encode_frames, "Measured frames whose PNG encoding is also timed")
      ->capture_default_str();
  cmd->add_option("--scale-px-per-mm", args->scale_px_per_mm, "Image scale")->capture_default_str();
  cmd->add_option("--snapshot", args->snapshot, "Render this .snap instead of the synthetic bed")->check(CLI::ExistingFile);
  add_render_threads_option(cmd);
  cmd->add_option("--out", *out, "Write the results as JSON here");
  cmd->add_flag("--force-quads", args->force_quads, "Draw disks as two-triangle quads instead of point sprites");
  cmd->add_option("--save-frames", args->save_frames_dir, "Also save the first measured frame's PNGs in this folder");
  cmd->callback([args, out] {
    args->llvmpipe_threads = render_threads_setting();
    const nlohmann::json j = workflow::run_render_bench(*args);
    print_summary(j, *args);
    if (!out->empty()) write_file_atomic(*out, j.dump(2) + "\n");
  });
}

}  // namespace rootdem::cli
