#pragma once
// Runs a sweep's runs: here, as concurrent `rootdem simulate` processes (--jobs); a slice of it
// (--shard I/N, for Slurm job arrays or GNU parallel); or under MPI, each rank taking every size-th
// run in-process. Finished runs are skipped; a killed run resumes from its checkpoint; a failed
// run is recorded and the others go on. Every invocation rewrites DIR/sweep.csv from the run
// directories it finds.
#include <filesystem>
#include <optional>
#include <string>

#include "workflow/sweep_plan.hpp"

namespace rootdem::workflow {

struct SweepOptions {
  std::filesystem::path out;
  int jobs = 1;
  int threads_per_job = 0;        // 0: cores / jobs
  int shard_index = 0, shard_count = 1;
  bool render = true;
  std::string bed_cache_dir;      // empty: the default cache
  bool retry_failed = false;
  bool gather_only = false;
  bool quiet = false;
};

struct SweepOutcome {
  std::size_t total = 0, done = 0, failed = 0, skipped = 0, pending = 0;
};

SweepOutcome run_sweep(const SweepPlan& plan, const SweepOptions& options);

// True when this process was started by an MPI launcher with more than one rank.
bool launched_under_mpi();

}  // namespace rootdem::workflow
