// rootdem bench: throughput of the DEM on the paper's settled 28,258-disk bed, in particle-steps
// per second (workflow/dem_bench.hpp), optionally with a full consolidation.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/commands.hpp"
#include "common/atomic_file.hpp"
#include "workflow/dem_bench.hpp"

namespace rootdem::cli {

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<workflow::DemBenchOptions>();
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("bench", "Time the DEM on the paper's settled bed (particle-steps per second)");
  cmd->add_option("--scene", args->scene, "Scene whose bed is timed (default: the paper's uniform bed)");
  cmd->add_option("--set", args->overrides, "Override a scene key: dotted.key=value (repeatable)");
  cmd->add_option("--threads", args->threads, "OpenMP threads")->check(CLI::Range(0, 256));
  cmd->add_option("--steps", args->steps, "Steps timed on the settled bed")->check(CLI::Range(1, 10'000'000));
  cmd->add_option("--bed-cache", args->bed_cache_dir, "Folder of consolidated beds");
  cmd->add_flag("--consolidation", args->consolidation, "Also time a full consolidation from scratch");
  cmd->add_flag("--growth", args->growth, "Also time the scene's growth phase (growth.duration_s) on the bed");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress line");
  cmd->add_option("--out", *out, "JSON file for the figures")->required();
  cmd->callback([args, out] {
    const nlohmann::json j = workflow::run_dem_bench(*args);
    std::printf("particle_steps_per_s %.4g (%d threads, %zu particles, %llu steps, %.3f s)\n",
                j["particle_steps_per_s"].get<double>(), j["threads"].get<int>(), j["particles"].get<std::size_t>(),
                static_cast<unsigned long long>(args->steps), j["wall_time_s"].get<double>());
    if (args->consolidation) std::printf("consolidation_wall_s %.2f\n", j["consolidation_wall_s"].get<double>());
    write_file_atomic(*out, j.dump(2) + "\n");
  });
}

}  // namespace rootdem::cli
