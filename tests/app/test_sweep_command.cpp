// rootdem sweep: expansion, resume after a kill, shards and MPI give the rows of a plain run, and a
// bad sweep file is refused before anything runs.
#include <chrono>
#include <unistd.h>
#include <csignal>
#include <gtest/gtest.h>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>
#include <thread>

#include "tests/support/lock_holder.hpp"
#include "tests/support/rootdem_command.hpp"
#include "workflow/run_lock.hpp"
#include "workflow/sweep_table.hpp"

namespace rootdem {

namespace fs = std::filesystem;
using test::run_rootdem;

namespace {

const std::string kSweep = test::source_path("experiments/sweeps/smoke.toml").string();

// sweep.csv without the timing columns (wall time, throughput), which differ between runs.
std::string rows_without_timing(const fs::path& csv) {
  const workflow::SweepTable table = workflow::read_sweep_table(csv);
  std::ostringstream out;
  for (const auto& column : table.columns)
    if (column != "wall_time_s" && column != "particle_steps_per_s") out << column << ',';
  out << '\n';
  for (const auto& row : table.rows) {
    for (const auto& column : table.columns)
      if (column != "wall_time_s" && column != "particle_steps_per_s") out << row.at(column) << ',';
    out << '\n';
  }
  return out.str();
}

// A pid no process has: a child that has exited and been reaped.
int gone_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

// A child process holding run directory `dir`, as a killed sweep's dying run does, for `hold_ms`.
pid_t hold_run_directory(const fs::path& dir, int hold_ms) {
  fs::create_directories(dir);
  return test::hold_lock_in_child(dir / workflow::kRunLockFile, hold_ms);
}

std::vector<std::string> sweep_args(const fs::path& out, const fs::path& beds) {
  return {"sweep", kSweep, "--out", out.string(), "--bed-cache", beds.string(), "--no-render", "-q", "--threads-per-run", "1"};
}

}  // namespace

TEST(SweepCommand, ExpandsRunsAndGathers) {
  const fs::path dir = test::temp_dir("sweep");
  auto args = sweep_args(dir / "clean", dir / "beds");
  args.insert(args.end(), {"--jobs", "2"});
  const auto r = run_rootdem(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("8 runs, 8 done, 0 failed"), std::string::npos) << r.output;
  const std::string rows = rows_without_timing(dir / "clean" / "sweep.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 9);
  EXPECT_EQ(rows.find(",pending,"), std::string::npos);
  // Shards 0/2 and 1/2, then a gather, give the same table.
  for (const char* shard : {"0/2", "1/2"}) {
    auto s = sweep_args(dir / "sharded", dir / "beds");
    s.insert(s.end(), {"--shard", shard});
    EXPECT_EQ(run_rootdem(s).exit_code, 0);
  }
  auto g = sweep_args(dir / "sharded", dir / "beds");
  g.push_back("--gather");
  EXPECT_EQ(run_rootdem(g).exit_code, 0);
  EXPECT_EQ(rows_without_timing(dir / "sharded" / "sweep.csv"), rows);
#ifdef ROOTDEM_MPIEXEC
  // Open MPI's runtime keeps its parameter strings until exit; LeakSanitizer reports them without
  // symbols (so no suppression can name them), hence leak checking is off for the ranks only.
  const std::string mpi = std::string(ROOTDEM_MPIEXEC) +
                          " -n 2 --allow-run-as-root --oversubscribe -x ASAN_OPTIONS=detect_leaks=0 " + ROOTDEM_EXE + " sweep " +
                          kSweep + " --out " + (dir / "mpi").string() + " --bed-cache " + (dir / "beds").string() +
                          " --no-render -q --threads-per-run 1 > " + (dir / "mpi.log").string() + " 2>&1";
  ASSERT_EQ(std::system(mpi.c_str()), 0) << test::read_bytes(dir / "mpi.log");
  EXPECT_EQ(rows_without_timing(dir / "mpi" / "sweep.csv"), rows);
#endif
  fs::remove_all(dir);
}

TEST(SweepCommand, ResumesAfterAKillWithoutRedoingFinishedRuns) {
  const fs::path dir = test::temp_dir("sweepkill");
  ASSERT_EQ(run_rootdem(sweep_args(dir / "clean", dir / "beds")).exit_code, 0);
  const int pid = test::start_rootdem(sweep_args(dir / "killed", dir / "beds"), dir / "killed.log");
  auto finished = [&] {
    int n = 0;
    if (fs::exists(dir / "killed" / "runs"))
      for (const auto& e : fs::directory_iterator(dir / "killed" / "runs")) n += fs::exists(e.path() / "summary.json");
    return n;
  };
  const auto t0 = std::chrono::steady_clock::now();
  while (finished() < 3 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the orphaned run may still finish
  std::map<std::string, fs::file_time_type> stamps;
  for (const auto& e : fs::directory_iterator(dir / "killed" / "runs"))
    if (fs::exists(e.path() / "summary.json")) stamps[e.path().filename().string()] = fs::last_write_time(e.path() / "summary.json");
  ASSERT_GE(stamps.size(), 3u);
  ASSERT_LT(stamps.size(), 8u) << "the sweep finished before it could be killed";
  const auto r = run_rootdem(sweep_args(dir / "killed", dir / "beds"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const auto& [id, t] : stamps)
    EXPECT_EQ(fs::last_write_time(dir / "killed" / "runs" / id / "summary.json"), t) << id << " was run again";
  EXPECT_EQ(rows_without_timing(dir / "killed" / "sweep.csv"), rows_without_timing(dir / "clean" / "sweep.csv"));
  fs::remove_all(dir);
}

// The two faults a SIGKILL of a sweep left (experiments/FAULTS.md): a dying run still holding its
// directory when the sweep is run again, and a stale temporary in a run that had finished.
TEST(SweepCommand, WaitsForADyingRunAndSweepsStaleTemporariesOfFinishedRuns) {
  const fs::path dir = test::temp_dir("sweepfaults");
  auto gather = sweep_args(dir / "s", dir / "beds");
  gather.push_back("--gather");
  ASSERT_EQ(run_rootdem(gather).exit_code, 0);
  const auto plan = workflow::read_sweep_table(dir / "s" / "sweep.csv");
  ASSERT_GE(plan.rows.size(), 4u);
  auto shard = [&](const char* s) {
    auto a = sweep_args(dir / "s", dir / "beds");
    a.insert(a.end(), {"--shard", s});
    return a;
  };
  // Shard 1/4 holds rows 1, 5, ...: row 1's directory is held for 1.5 s when the sweep starts.
  const fs::path held = dir / "s" / "runs" / plan.rows[1].at("id");
  const pid_t holder = hold_run_directory(held, 1500);
  ASSERT_GT(holder, 0);
  const auto r = run_rootdem(shard("1/4"));
  ::waitpid(holder, nullptr, 0);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(workflow::run_state(held), workflow::RunState::Done);
  // A finished run holding a dead process's checkpoint temporary: the next sweep removes it.
  const fs::path stale = held / ("checkpoint.rdck.tmp" + std::to_string(gone_pid()));
  std::ofstream(stale) << "half a checkpoint";
  ASSERT_EQ(run_rootdem(shard("1/4")).exit_code, 0);
  EXPECT_FALSE(fs::exists(stale));
  fs::remove_all(dir);
}

TEST(SweepCommand, UnknownKeyIsRefusedBeforeAnythingRuns) {
  const fs::path dir = test::temp_dir("sweepbad");
  const fs::path file = dir / "bad.toml";
  std::ofstream(file) << "[sweep]\nscene = \"" << test::source_path("tests/scenes/tiny.toml").string()
                      << "\"\nseeds = 2\n[parameters]\n\"root.elongation_rte_mm_s\" = [1.0, 2.0]\n";
  const auto r = run_rootdem({"sweep", file.string(), "--out", (dir / "out").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("unknown key 'elongation_rte_mm_s'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "runs"));
  std::ofstream(file) << "[sweep]\nscene = \"x.toml\"\nseed = 2\n";
  EXPECT_NE(run_rootdem({"sweep", file.string(), "--out", (dir / "out").string()}).output.find("unknown key 'seed'"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace rootdem
