#include "workflow/sweep_guard.hpp"

#include <cstdlib>
#include "common/json.hpp"

#include "workflow/sweep_runner.hpp"
#include "workflow/sweep_table.hpp"
#include "common/atomic_file.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

// This process's MPI rank and size from the launcher's environment (1 rank without MPI).
std::pair<int, int> mpi_rank_and_size() {
  if (!launched_under_mpi()) return {0, 1};
  for (const auto& [rank, size] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"}, std::pair{"PMI_RANK", "PMI_SIZE"},
                                   std::pair{"PMIX_RANK", "PMIX_SIZE"}}) {
    const char* r = std::getenv(rank);
    const char* s = std::getenv(size);
    if (r && s) return {std::atoi(r), std::atoi(s)};
  }
  return {0, 1};
}

}  // namespace

std::vector<std::unique_ptr<DirectoryLock>> lock_sweep_directory(const SweepOptions& o) {
  std::vector<std::unique_ptr<DirectoryLock>> locks;
  if (o.gather_only || o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count) return locks;
  const auto [rank, ranks] = mpi_rank_and_size();
  const bool whole = o.shard_count == 1 && ranks == 1;
  const std::string advice = "wait for it to finish, or give each process its own --shard I/N";
  locks.push_back(std::make_unique<DirectoryLock>(o.out, ".rootdem-sweep.lock",
                                                  whole ? DirectoryLock::Mode::Exclusive : DirectoryLock::Mode::Shared,
                                                  "sweep", advice));
  if (!whole) {
    const std::string slice = "shard-" + std::to_string(o.shard_index) + "-of-" + std::to_string(o.shard_count) + "-rank-" +
                              std::to_string(rank) + "-of-" + std::to_string(ranks);
    locks.push_back(std::make_unique<DirectoryLock>(o.out, ".rootdem-sweep-" + slice + ".lock", DirectoryLock::Mode::Exclusive,
                                                    "sweep of the same slice", advice));
  }
  // Temporaries a killed sweep (or its runs) left behind; live writers' are kept.
  remove_stale_temps(o.out);
  return locks;
}

SweepStatus sweep_status(const SweepPlan& plan, const fs::path& out) {
  SweepStatus s;
  s.runs = plan.runs.size();
  for (const auto& run : plan.runs) {
    std::string message;
    switch (run_state(out / "runs" / run.id, &message)) {
      case RunState::Done: ++s.done; break;
      case RunState::Failed:
        ++s.failed;
        s.failed_runs.emplace_back(run.id, message);
        break;
      case RunState::Pending: ++s.pending; break;
    }
  }
  return s;
}

void write_sweep_status(const SweepPlan& plan, const SweepStatus& s, const fs::path& out) {
  nlohmann::json j;
  j["sweep"] = plan.name;
  j["runs"] = s.runs;
  j["done"] = s.done;
  j["failed"] = s.failed;
  j["pending"] = s.pending;
  j["failed_runs"] = nlohmann::json::array();
  for (const auto& [id, message] : s.failed_runs) j["failed_runs"].push_back({{"id", id}, {"message", message}});
  write_file_atomic(out / "sweep.json", j.dump(2) + "\n");
}

}  // namespace rootdem::workflow
