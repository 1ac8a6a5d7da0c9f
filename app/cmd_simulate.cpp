// rootdem simulate SCENE --out DIR: one scene run with its run files (workflow/simulate_run.hpp).
#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "workflow/simulate_run.hpp"

namespace rootdem::cli {

void add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<workflow::SimulateArgs>();
  auto* cmd = app.add_subcommand("simulate", "Run a scene: consolidate the bed (or reuse it), grow the root, write the run files");
  cmd->add_option("scene", args->scene, "Scene file (TOML); omitted with --resume");
  cmd->add_option("--out", args->out, "Run directory")->required();
  cmd->add_option("--set", args->overrides, "Override a scene key: dotted.key=value (repeatable)");
  cmd->add_option("--bed-cache", args->bed_cache_dir, "Folder of consolidated beds (default $ROOTDEM_BED_CACHE or ~/.cache/rootdem/beds)");
  cmd->add_flag("!--no-bed-cache", args->bed_cache, "Always consolidate, never read or write the bed cache");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: the scene's, else all cores)")->check(CLI::Range(0, 256));
  cmd->add_option("--threads-file", args->threads_file,
                  "Re-read the thread count from this file every second (how `sweep` shares freed cores)");
  cmd->add_option("--scale-px-per-mm", args->scale_px_per_mm, "Frame scale (default: the scene's)");
  cmd->add_flag("!--no-render", args->render, "Save snapshots but draw no frames");
  cmd->add_flag("--resume", args->resume, "Continue a killed run in --out from its last checkpoint");
  cmd->add_flag("--allow-unstable", args->allow_unstable, "Run even when dt_s exceeds the predicted critical step");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress line");
  cmd->callback([args] { workflow::run_simulate(*args); });
}

}  // namespace rootdem::cli
