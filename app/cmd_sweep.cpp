// rootdem sweep SWEEP.toml --out DIR: every run of a parameter/seed sweep, here, sharded or under MPI.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/commands.hpp"
#include "workflow/sweep_guard.hpp"
#include "workflow/sweep_runner.hpp"
#include "common/error.hpp"

namespace rootdem::cli {

using namespace rootdem::workflow;

namespace {

struct SweepArgs {
  std::string file;
  SweepOptions options;
  std::string shard;
};

void parse_shard(const std::string& s, SweepOptions& o) {
  const auto slash = s.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument(s);
    o.shard_index = std::stoi(s.substr(0, slash));
    o.shard_count = std::stoi(s.substr(slash + 1));
  } catch (const std::exception&) {
    throw InputError("--shard '" + s + "': expected I/N, e.g. 0/4");
  }
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "Run a parameter/seed sweep (resumable; --jobs, --shard I/N or mpirun)");
  cmd->add_option("sweep", args->file, "Sweep file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->options.out, "Sweep directory (runs/<id>/ and sweep.csv)")->required();
  cmd->add_option("--jobs", args->options.jobs, "Runs at once on this machine")->check(CLI::Range(1, 256));
  cmd->add_option("--threads-per-run", args->options.threads_per_job, "OpenMP threads of each run (default cores/jobs)")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--shard", args->shard, "Run only slice I of N (0-based), e.g. for a Slurm job array");
  cmd->add_option("--bed-cache", args->options.bed_cache_dir, "Folder of consolidated beds shared by the runs");
  cmd->add_flag("!--no-render", args->options.render, "Runs save snapshots but draw no frames");
  cmd->add_flag("--retry-failed", args->options.retry_failed, "Run failed runs again");
  cmd->add_flag("--gather", args->options.gather_only, "Only rewrite sweep.csv from the finished runs");
  cmd->add_flag("-q,--quiet", args->options.quiet, "No progress line");
  cmd->callback([args] {
    if (!args->shard.empty()) parse_shard(args->shard, args->options);
    const SweepPlan plan = load_sweep(args->file);
    const auto locks = lock_sweep_directory(args->options);
    const SweepOutcome r = run_sweep(plan, args->options);
    std::printf("sweep %s: %zu runs, %zu done, %zu failed%s\n", plan.name.c_str(), plan.runs.size(), r.done, r.failed,
                r.pending ? (", " + std::to_string(r.pending) + " pending").c_str() : "");
    // The directory's state over the whole plan (other shards' runs included), beside sweep.csv.
    const SweepStatus status = sweep_status(plan, args->options.out);
    write_sweep_status(plan, status, args->options.out);
    if (r.failed > 0)
      throw RunFailed(std::to_string(r.failed) + " of " + std::to_string(r.total) + " runs failed (see " +
                      (args->options.out / "sweep.json").string() + ")");
  });
}

}  // namespace rootdem::cli
