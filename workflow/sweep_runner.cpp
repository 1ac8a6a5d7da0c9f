#include "workflow/sweep_runner.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <omp.h>
#include <set>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <fstream>
#include "common/json.hpp"

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/spawn_logged.hpp"
#include "sim/bed_cache.hpp"
#include "workflow/run_lock.hpp"
#include "workflow/simulate_run.hpp"
#include "workflow/sweep_runner_cores.hpp"
#include "workflow/sweep_table.hpp"

#ifdef ROOTDEM_HAVE_MPI
#include <mpi.h>
#endif

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// How long a run directory held by another process is waited for before its run is started anyway
// (and refused, exit status 3, when the holder is a live `rootdem simulate`).
constexpr std::chrono::seconds kDyingRunWait{30};

struct Job {
  const SweepRun* run;
  fs::path bed_file;  // its consolidated bed in the cache: runs sharing a bed wait for the first to build it
};

fs::path self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw EnvironmentError("cannot locate the rootdem executable for sweep runs: " + ec.message());
  return p;
}

std::vector<std::string> simulate_argv(const SweepPlan& plan, const SweepRun& run, const SweepOptions& o,
                                       const fs::path& run_dir, const fs::path& cache, const fs::path& threads_file) {
  std::vector<std::string> argv{self_exe().string(), "simulate", plan.scene.string(), "--out", run_dir.string(), "-q",
                                "--bed-cache", cache.string()};
  for (const auto& a : plan.assignments(run)) {
    argv.push_back("--set");
    argv.push_back(a.key + "=" + a.value);
  }
  if (fs::exists(run_dir / "checkpoint.rdck")) {
    // A killed run continues from its checkpoint; its scene.toml holds the overrides.
    argv = {argv[0], "simulate", "--resume", "--out", run_dir.string(), "-q", "--bed-cache", cache.string()};
  }
  if (!o.render) argv.push_back("--no-render");
  if (!threads_file.empty()) argv.insert(argv.end(), {"--threads-file", threads_file.string()});
  return argv;
}

pid_t spawn_run(const std::vector<std::string>& args, const fs::path& log, int threads) {
  std::vector<std::string> env;
  for (const std::string& kv : current_environment())
    if (kv.rfind("OMP_NUM_THREADS=", 0) != 0 && kv.rfind("OMP_WAIT_POLICY=", 0) != 0 && kv.rfind("ROOTDEM_PARENT_PID=", 0) != 0)
      env.push_back(kv);
  // The run dies with this process (app/main.cpp), so a killed sweep leaves no orphan behind.
  env.push_back("ROOTDEM_PARENT_PID=" + std::to_string(::getpid()));
  env.push_back("OMP_NUM_THREADS=" + std::to_string(threads));
  // Several runs share the cores: threads that wait sleep instead of spinning.
  env.push_back("OMP_WAIT_POLICY=passive");
  return spawn_logged(args, env, log);
}

// A run that ended without a summary (refused input, crash, kill) gets one saying so, with the
// last line its process printed.
void record_failure(const fs::path& dir, int wait_status) {
  std::string last;
  std::ifstream log(dir / "log.txt");
  for (std::string line; std::getline(log, line);)
    if (!line.empty()) last = line;
  const std::size_t cr = last.find_last_of('\r');
  if (cr != std::string::npos) last = last.substr(cr + 1);
  nlohmann::json j;
  j["status"] = "failed";
  j["message"] = last.empty() ? "exited with status " + std::to_string(WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1) : last;
  write_file_atomic(dir / "summary.json", j.dump(2) + "\n");
}

void progress(const SweepOptions& o, std::size_t done, std::size_t failed, std::size_t running, std::size_t total,
              Clock::time_point t0, std::size_t finished_here) {
  if (o.quiet) return;
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::size_t left = total - done - failed;
  const double eta = finished_here ? elapsed / double(finished_here) * double(left) : 0.0;
  std::fprintf(stderr, "%s[sweep] %zu/%zu done, %zu failed, %zu running, ETA %.0f s%s", ::isatty(2) ? "\r" : "", done,
               total, failed, running, eta, ::isatty(2) ? "   " : "\n");
  std::fflush(stderr);
}

// True (and counted in `out`) for a run this sweep leaves alone: finished, or failed without
// --retry-failed.
bool skip_run(const fs::path& dir, const SweepOptions& o, SweepOutcome& out) {
  const auto state = run_state(dir);
  if (state == RunState::Pending || (state == RunState::Failed && o.retry_failed)) return false;
  ++out.skipped;
  (state == RunState::Done ? out.done : out.failed) += 1;
  // A finished run may hold a temporary of a process killed while it was dying (see run_lock.hpp).
  if (state == RunState::Done) remove_stale_temps(dir, true);
  return true;
}

// The runs still to do, those that build a bed first (the longest) at the front.
std::vector<Job> run_queue(const std::vector<Job>& mine, const SweepOptions& o, SweepOutcome& out) {
  std::vector<Job> todo;
  std::vector<bool> needs_bed;
  for (const auto& job : mine) {
    if (skip_run(o.out / "runs" / job.run->id, o, out)) continue;
    todo.push_back(job);
    needs_bed.push_back(!fs::exists(job.bed_file));
  }
  std::vector<Job> queue;
  for (std::size_t k : longest_first(needs_bed)) queue.push_back(todo[k]);
  return queue;
}

SweepOutcome run_local(const SweepPlan& plan, const SweepOptions& o, const std::vector<Job>& mine, const fs::path& cache) {
  SweepOutcome out;
  out.total = mine.size();
  std::vector<Job> queue = run_queue(mine, o, out);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::max(1, o.jobs);
  // --threads-per-run fixes every run's threads; otherwise the cores are re-shared among the runs
  // going at every start and end (each run re-reads its thread count from a file in its directory).
  const bool adaptive = o.threads_per_job <= 0;
  struct Running {
    pid_t pid;
    Job job;
    fs::path dir;
    int threads;
  };
  std::vector<Running> running;    // in start order
  std::set<fs::path> building;  // beds whose first run is under way
  auto threads_file = [](const fs::path& dir) { return dir / "threads"; };
  auto reshare = [&] {
    if (!adaptive) return;
    const std::vector<int> share = share_cores(cores, running.size());
    for (std::size_t k = 0; k < running.size(); ++k) {
      if (running[k].threads == share[k]) continue;
      running[k].threads = share[k];
      write_file_atomic(threads_file(running[k].dir), std::to_string(share[k]) + "\n");
    }
  };
  const auto t0 = Clock::now();
  std::size_t finished_here = 0;
  while (!queue.empty() || !running.empty()) {
    // Start what may start: a run whose bed is being built by another waits for it.
    for (auto it = queue.begin(); it != queue.end() && static_cast<int>(running.size()) < jobs;) {
      const bool bed_ready = fs::exists(it->bed_file);
      if (!bed_ready && building.count(it->bed_file)) {
        ++it;
        continue;
      }
      const fs::path dir = o.out / "runs" / it->run->id;
      fs::create_directories(dir);
      // A dying run of a killed sweep may still hold the directory; the run started now would fail.
      wait_for_run_directory(dir, kDyingRunWait);
      const int threads = adaptive ? share_cores(cores, running.size() + 1).back() : o.threads_per_job;
      if (adaptive) write_file_atomic(threads_file(dir), std::to_string(threads) + "\n");
      const pid_t pid = spawn_run(simulate_argv(plan, *it->run, o, dir, cache, adaptive ? threads_file(dir) : fs::path{}),
                                  dir / "log.txt", threads);
      if (!bed_ready) building.insert(it->bed_file);
      running.push_back({pid, *it, dir, threads});
      it = queue.erase(it);
    }
    reshare();
    progress(o, out.done, out.failed, running.size(), out.total, t0, finished_here);
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    auto it = std::find_if(running.begin(), running.end(), [&](const Running& r) { return r.pid == pid; });
    if (it == running.end()) continue;
    building.erase(it->job.bed_file);
    const fs::path dir = it->dir;
    fs::remove(threads_file(dir));
    if (run_state(dir) == RunState::Pending) record_failure(dir, status);
    const auto state = run_state(dir);
    if (state == RunState::Done) remove_stale_temps(dir, true);
    if (state == RunState::Done) ++out.done;
    else ++out.failed;  // includes a run that died without a summary (its log.txt says why)
    ++finished_here;
    running.erase(it);
  }
  progress(o, out.done, out.failed, 0, out.total, t0, finished_here);
  if (!o.quiet && ::isatty(2)) std::fputc('\n', stderr);
  return out;
}

#ifdef ROOTDEM_HAVE_MPI
// Under MPI each rank runs its runs one after another in-process, with its own threads.
SweepOutcome run_in_process(const SweepPlan& plan, const SweepOptions& o, const std::vector<Job>& mine, const fs::path& cache,
                            int rank) {
  SweepOutcome out;
  out.total = mine.size();
  for (const auto& job : mine) {
    const fs::path dir = o.out / "runs" / job.run->id;
    if (skip_run(dir, o, out)) continue;
    SimulateArgs args;
    args.out = dir.string();
    args.bed_cache_dir = cache.string();
    args.render = o.render;
    args.quiet = true;
    args.threads = o.threads_per_job;
    if (fs::exists(dir / "checkpoint.rdck")) {
      args.resume = true;
    } else {
      args.scene = plan.scene.string();
      for (const auto& a : plan.assignments(*job.run)) args.overrides.push_back(a.key + "=" + a.value);
    }
    try {
      run_simulate(args);
      ++out.done;
    } catch (const std::exception& e) {
      ++out.failed;
      std::fprintf(stderr, "rank %d: run %s failed: %s\n", rank, job.run->id.c_str(), e.what());
    }
  }
  return out;
}
#endif

SweepOutcome gathered_outcome(const SweepPlan& plan, const SweepOptions& o) {
  write_sweep_table(plan, o.out);
  SweepOutcome out;
  out.total = plan.runs.size();
  for (const auto& r : plan.runs) {
    const auto s = run_state(o.out / "runs" / r.id);
    (s == RunState::Done ? out.done : s == RunState::Failed ? out.failed : out.pending) += 1;
  }
  return out;
}

}  // namespace

bool launched_under_mpi() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(var); v && std::atoi(v) > 1) return true;
  return false;
}

SweepOutcome run_sweep(const SweepPlan& plan, const SweepOptions& o) {
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw InputError("--shard " + std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count) +
                     ": allowed I/N with 0 <= I < N");
  fs::create_directories(o.out / "runs");
  const fs::path cache = o.bed_cache_dir.empty() ? default_bed_cache_dir() : fs::path(o.bed_cache_dir);
  if (o.gather_only) return gathered_outcome(plan, o);
  int rank = 0, size = 1;
  const bool mpi = launched_under_mpi();
#ifdef ROOTDEM_HAVE_MPI
  if (mpi) {
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
#else
  if (mpi) throw EnvironmentError("launched under MPI, but this rootdem was built without MPI (install libopenmpi-dev and rebuild)");
#endif
  // This process's share: shard slice, then MPI rank slice, by position in the plan.
  std::vector<Job> mine;
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(o.shard_count)) != o.shard_index) continue;
    const std::size_t local = k / static_cast<std::size_t>(o.shard_count);
    if (static_cast<int>(local % static_cast<std::size_t>(size)) != rank) continue;
    mine.push_back({&plan.runs[k], bed_path(cache, load_scene(plan.scene, plan.assignments(plan.runs[k])))});
  }
  SweepOutcome out;
  if (!mpi) {
    out = run_local(plan, o, mine, cache);
  } else {
#ifdef ROOTDEM_HAVE_MPI
    out = run_in_process(plan, o, mine, cache, rank);
    long counts[2] = {static_cast<long>(out.done), static_cast<long>(out.failed)};
    long totals[2] = {0, 0};
    MPI_Allreduce(counts, totals, 2, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    out.done = static_cast<std::size_t>(totals[0]);
    out.failed = static_cast<std::size_t>(totals[1]);
    out.total = plan.runs.size();
#endif
  }
  if (rank == 0) write_sweep_table(plan, o.out);
#ifdef ROOTDEM_HAVE_MPI
  if (mpi) MPI_Finalize();
#endif
  return out;
}

}  // namespace rootdem::workflow
