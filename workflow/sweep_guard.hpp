#pragma once
// What keeps two `rootdem sweep` processes from spoiling one sweep directory, and what a sweep
// says about itself when it is done.
//
// Lock: a whole sweep holds DIR/.rootdem-sweep.lock exclusively; a slice (--shard I/N, or an MPI
// rank) holds it shared plus its own slice lock, so disjoint slices run side by side (Slurm job
// arrays, GNU parallel) while a second whole sweep, or the same slice twice, is refused at once
// with exit status 3. `--gather` takes no lock: it only reads run directories and replaces
// sweep.csv atomically. Each run directory is further locked by its own `rootdem simulate`.
//
// Status: DIR/sweep.json, over the whole plan (every run directory, whoever ran it):
//   {"sweep", "runs", "done", "failed", "pending", "failed_runs": [{"id", "message"}]}
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "workflow/sweep_plan.hpp"
#include "common/dir_lock.hpp"

namespace rootdem::workflow {

struct SweepOptions;

// The locks of this sweep process (empty for --gather or an out-of-range shard, which run_sweep
// refuses). Throws EnvironmentError when another process holds a conflicting lock.
std::vector<std::unique_ptr<DirectoryLock>> lock_sweep_directory(const SweepOptions& options);

struct SweepStatus {
  std::size_t runs = 0, done = 0, failed = 0, pending = 0;
  std::vector<std::pair<std::string, std::string>> failed_runs;  // id, message
};

SweepStatus sweep_status(const SweepPlan& plan, const std::filesystem::path& out);
void write_sweep_status(const SweepPlan& plan, const SweepStatus& status, const std::filesystem::path& out);

}  // namespace rootdem::workflow
