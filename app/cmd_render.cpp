// rootdem render: re-renders a finished run's saved snapshots into frames (workflow/rerender_run.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include "common/json.hpp"

#include "app/commands.hpp"
#include "app/render_threads.hpp"
#include "workflow/rerender_run.hpp"

namespace rootdem::cli {

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<workflow::RerenderOptions>();
  auto* cmd = app.add_subcommand("render", "Re-render a finished run's saved snapshots into PNG frames (no display needed)");
  cmd->add_option("RUN_DIR", args->run_dir, "Run directory holding snapshots/*.snap")->required();
  cmd->add_option("--out", args->out_dir, "Folder for the frames, render.json and the movie")->required();
  cmd->add_option("--scale-px-per-mm", args->scale_px_per_mm, "Image scale, 0.5-50 px/mm")->capture_default_str();
  cmd->add_option("--view", args->view, "photo, mask, both (photo and mask) or forces (force chains)")->capture_default_str();
  cmd->add_option_function<double>(
      "--force-scale-N", [args](const double& f) { args->force_scale_N = f; },
      "Forces view: normal force drawn at full width and top colour (default: the run's 99th percentile, rounded up)");
  cmd->add_option("--force-width-mm", args->force_width_mm, "Forces view: line width at the force scale, (0, 10] mm")
      ->capture_default_str();
  cmd->add_option("--colour-map", args->colour_map, "Forces view: viridis or cividis")->capture_default_str();
  cmd->add_option("--margin-mm", args->margin_mm, "Border around the soil box, 0-100 mm")->capture_default_str();
  cmd->add_flag("--frame", args->frame, "Draw the soil-box outline on the photo view");
  cmd->add_flag("--scale-bar", args->scale_bar, "Draw a scale bar on the photo view");
  cmd->add_flag("--movie", args->movie, "Also write growth.mp4 from the frames");
  cmd->add_option("--fps", args->fps, "Movie frame rate")->capture_default_str();
  add_render_threads_option(cmd);
  cmd->callback([args] {
    const nlohmann::json summary = workflow::rerender_run(*args, [](const std::string& stem, double render_ms, double encode_ms) {
      std::printf("%s: %.1f ms render, %.1f ms PNG\n", stem.c_str(), render_ms, encode_ms);
    });
    if (summary.contains("movie"))
      std::printf("movie: %s (%s, %zu frames)\n", (std::filesystem::path(args->out_dir) / summary["movie"]["file"].get<std::string>()).string().c_str(),
                  summary["movie"]["codec"].get<std::string>().c_str(), summary["frames"].size());
    std::printf("rendered %zu snapshot(s) into %s: %.1f ms render + %.1f ms PNG per frame\n", summary["frames"].size(),
                args->out_dir.c_str(), summary["render_ms_per_frame"].get<double>(), summary["png_encode_ms_per_frame"].get<double>());
  });
}

}  // namespace rootdem::cli
