// The exit status is a contract (README.md, "Exit status"): one test per status, each through the
// program as a user or a script runs it. Faults of the machine come from the writer's injection
// hook (ROOTDEM_WRITE_FAULT), and from a real small file system where this machine lets a test
// mount one.
#include <gtest/gtest.h>

#include <fstream>
#include "common/json.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include "common/dir_lock.hpp"
#include "tests/support/rootdem_command.hpp"

namespace rootdem {

namespace fs = std::filesystem;
using test::run_rootdem;
using test::source_path;

namespace {

// The tiny scene shrunk to a run of about a second in Release (600 disks, 20 ms of growth).
std::vector<std::string> small_run(const fs::path& out, const fs::path& beds) {
  return {"simulate", source_path("tests/scenes/tiny.toml").string(), "--out", out.string(), "--bed-cache", beds.string(),
          "-q", "--threads", "1", "--no-render",
          "--set", "soil.count=600", "--set", "box.generation_height_mm=70.0", "--set", "consolidation.duration_s=0.12",
          "--set", "root.n0_y_mm=22.0", "--set", "growth.duration_s=0.02", "--set", "output.times_s=[0.0, 0.02]"};
}

std::string last_line(const std::string& s) {
  std::string t = s;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return t.substr(t.find_last_of('\n') == std::string::npos ? 0 : t.find_last_of('\n') + 1);
}

// Files a writer left half-done: temporaries, or empty files.
std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> bad;
  if (!fs::exists(dir)) return bad;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    const bool lock = name.rfind(".rootdem-", 0) == 0;
    if (name.find(".tmp") != std::string::npos || (!lock && fs::file_size(e.path()) == 0)) bad.push_back(e.path().string());
  }
  return bad;
}

std::string sweep_file(const fs::path& dir, int seeds, const std::string& extra_overrides) {
  const fs::path file = dir / "sweep.toml";
  std::ofstream(file) << "[sweep]\nname = \"exit\"\nscene = \"" << source_path("tests/scenes/tiny.toml").string()
                      << "\"\nseeds = " << seeds << "\n[overrides]\n\"soil.count\" = 600\n\"box.generation_height_mm\" = 70.0\n"
                      << "\"consolidation.duration_s\" = 0.12\n\"root.n0_y_mm\" = 22.0\n\"growth.duration_s\" = 0.02\n"
                      << "\"output.times_s\" = [0.0, 0.02]\n" << extra_overrides;
  return file.string();
}

}  // namespace

TEST(ExitStatus, Success0) {
  EXPECT_EQ(run_rootdem({"--version"}).exit_code, 0);
  const auto r = run_rootdem({"check", source_path("tests/scenes/tiny.toml").string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(ExitStatus, BadInput2) {
  auto r = run_rootdem({"check", source_path("tests/scenes/tiny.toml").string(), "--no-such-option"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run_rootdem({"check", source_path("tests/scenes/tiny.toml").string(), "--set", "numerics.dt_z=1"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("rootdem: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dt_z"), std::string::npos) << r.output;
  // The fault hook itself is input, and says what it allows.
  r = run_rootdem({"check", source_path("tests/scenes/tiny.toml").string(), "--json", "x.json"}, {"ROOTDEM_WRITE_FAULT=ENOSPC"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("allowed ENOSPC@N"), std::string::npos) << r.output;
}

// A run that blows up is a failed run (1), not bad input (2) nor the machine (3): its summary
// says so.
TEST(ExitStatus, FailedRun1) {
  const fs::path dir = test::temp_dir("exit1");
  auto args = small_run(dir / "run", dir / "beds");
  args.insert(args.end(), {"--allow-unstable", "--set", "numerics.dt_s=5e-4"});
  const auto r = run_rootdem(args);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(last_line(r.output).rfind("rootdem: failed: ", 0), 0u) << r.output;
  const auto summary = nlohmann::json::parse(test::read_bytes(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  fs::remove_all(dir);
}

// A sweep whose runs fail exits 1 whatever their number, and counts them in its output and in
// sweep.json (the status once held the count, which collided with 2 and 3).
TEST(ExitStatus, SweepWithFailedRuns1CountsThemInItsJson) {
  const fs::path dir = test::temp_dir("exit1sweep");
  const std::string file = sweep_file(dir, 3, "\"numerics.allow_unstable\" = true\n\"numerics.dt_s\" = 5e-4\n");
  const auto r = run_rootdem({"sweep", file, "--out", (dir / "out").string(), "--bed-cache", (dir / "beds").string(), "-q",
                              "--no-render", "--threads-per-run", "1", "--jobs", "2"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("3 runs, 0 done, 3 failed"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(test::read_bytes(dir / "out" / "sweep.json"));
  EXPECT_EQ(j["runs"], 3);
  EXPECT_EQ(j["failed"], 3);
  EXPECT_EQ(j["done"], 0);
  ASSERT_EQ(j["failed_runs"].size(), 3u);
  EXPECT_FALSE(j["failed_runs"][0]["message"].get<std::string>().empty());
  fs::remove_all(dir);
}

// Each injected fault: exit 3, the path named, nothing half-written left.
TEST(ExitStatus, Environment3FullDiskReadOnlyAndDeviceErrorNameThePath) {
  const fs::path dir = test::temp_dir("exit3");
  const std::string scene = source_path("tests/scenes/tiny.toml").string();
  for (const char* fault : {"ENOSPC", "EROFS", "EIO"}) {
    const fs::path json = dir / (std::string(fault) + ".json");
    const auto r = run_rootdem({"check", scene, "--json", json.string()}, {std::string("ROOTDEM_WRITE_FAULT=") + fault + "@1"});
    EXPECT_EQ(r.exit_code, 3) << fault << ": " << r.output;
    EXPECT_NE(last_line(r.output).find("cannot write " + json.string()), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(json)) << fault;
  }
  EXPECT_NE(run_rootdem({"check", scene, "--json", (dir / "a.json").string()}, {"ROOTDEM_WRITE_FAULT=ENOSPC@1"}).output.find(
                "No space left on device"),
            std::string::npos);
  EXPECT_TRUE(leftovers(dir).empty()) << leftovers(dir).front();
  fs::remove_all(dir);
}

// A run whose disk fills up part-way stops with 3 and the file named, leaves nothing
// half-written, and runs to the end once there is room again.
TEST(ExitStatus, Environment3MidRunLeavesNoHalfWrittenFileAndTheRunCompletesLater) {
  const fs::path dir = test::temp_dir("exit3run");
  // Writes of a run: scene.toml, the bed, the first snapshot, ..., summary.json.
  for (const char* fault : {"ENOSPC@2", "EIO@3"}) {
    const auto r = run_rootdem(small_run(dir / "run", dir / "beds"), {std::string("ROOTDEM_WRITE_FAULT=") + fault});
    EXPECT_EQ(r.exit_code, 3) << fault << ": " << r.output;
    EXPECT_NE(last_line(r.output).find("cannot write " + dir.string()), std::string::npos) << r.output;
    EXPECT_TRUE(leftovers(dir).empty()) << fault << ": " << leftovers(dir).front();
    EXPECT_FALSE(fs::exists(dir / "run" / "summary.json")) << fault;
  }
  const auto r = run_rootdem(small_run(dir / "run", dir / "beds"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(leftovers(dir).empty());
  fs::remove_all(dir);
}

// Two writers of one directory: the second is refused with 3, naming the directory and the holder.
TEST(ExitStatus, Environment3ForADirectoryInUse) {
  const fs::path dir = test::temp_dir("exit3lock");
  {
    const DirectoryLock held(dir / "run", ".rootdem-run.lock", DirectoryLock::Mode::Exclusive, "test", "");
    const auto r = run_rootdem(small_run(dir / "run", dir / "beds"));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find((dir / "run").string() + ": in use by another rootdem simulate (pid " + std::to_string(::getpid())),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "run" / "scene.toml"));
  }
  const std::string file = sweep_file(dir, 1, "");
  const std::vector<std::string> sweep{"sweep", file, "--out", (dir / "sweep").string(), "--bed-cache", (dir / "beds").string(),
                                       "-q", "--no-render", "--threads-per-run", "1"};
  {
    const DirectoryLock held(dir / "sweep", ".rootdem-sweep.lock", DirectoryLock::Mode::Shared, "test", "");
    auto r = run_rootdem(sweep);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("in use by another rootdem sweep"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--shard I/N"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "sweep" / "runs"));
  }
  fs::remove_all(dir);
}

// A real small file system, where the machine allows a test to mount one (root, and mounts not
// refused): a full tmpfs and a read-only one. Skipped, saying so, elsewhere.
TEST(ExitStatus, Environment3OnARealFullAndReadOnlyFileSystem) {
  if (::geteuid() != 0 || std::system("unshare -m true >/dev/null 2>&1") != 0) GTEST_SKIP() << "needs root and mount namespaces";
  const fs::path dir = test::temp_dir("exit3fs");
  const fs::path mnt = dir / "mnt";
  fs::create_directories(mnt);
  const std::string tiny = source_path("tests/scenes/tiny.toml").string();
  struct Case {
    std::string options, says;
  };
  // The full one is filled to the last block before rootdem writes to it.
  for (const Case& c : {Case{"size=64k", "No space left on device"}, Case{"ro", "Read-only file system"}}) {
    const fs::path log = dir / "log.txt";
    const std::string fill = c.options == "ro" ? "" : "cat /dev/zero > " + (mnt / "fill").string() + " 2>/dev/null; ";
    // A private mount namespace: the mount vanishes with the command, whatever happens to the test.
    const std::string cmd = "unshare -m sh -c 'mount -t tmpfs -o " + c.options + " tmpfs " + mnt.string() + " || exit 99; " +
                            fill + ROOTDEM_EXE + " check " + tiny + " --json " + (mnt / "check.json").string() + "' >" +
                            log.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    if (WEXITSTATUS(status) == 99) GTEST_SKIP() << "this machine refuses tmpfs mounts";
    EXPECT_EQ(WEXITSTATUS(status), 3) << test::read_bytes(log);
    EXPECT_NE(test::read_bytes(log).find("cannot write " + (mnt / "check.json").string() + ": " + c.says), std::string::npos)
        << test::read_bytes(log);
  }
  fs::remove_all(dir);
}

TEST(ExitStatus, Internal4SaysPleaseReport) {
  const fs::path dir = test::temp_dir("exit4");
  const auto r = run_rootdem({"check", source_path("tests/scenes/tiny.toml").string(), "--json", (dir / "x.json").string()},
                             {"ROOTDEM_WRITE_FAULT=bug@1"});
  EXPECT_EQ(r.exit_code, 4) << r.output;
  const std::string line = last_line(r.output);
  EXPECT_EQ(line.rfind("rootdem: internal error: ", 0), 0u) << line;
  EXPECT_EQ(line.substr(line.size() - std::string("please report").size()), "please report") << line;
  fs::remove_all(dir);
}

// A report in which every check is skipped has decided nothing: 5, neither pass nor fail. The
// figures are not what this test is about: `true` stands in for the plot interpreter.
TEST(ExitStatus, Inconclusive5WhenNoCheckIsEvaluated) {
  const fs::path dir = test::temp_dir("exit5");
  const auto r = run_rootdem({"report", "--out", (dir / "out").string(), "--bed-cache", (dir / "beds").string(), "-q",
                              "--seeds", "1", "--cases", "uniform", "--skip-check", "all",
                              "--scene-uniform", source_path("tests/scenes/tiny.toml").string(),
                              "--set", "soil.count=600", "--set", "box.generation_height_mm=70.0",
                              "--set", "consolidation.duration_s=0.12", "--set", "root.n0_y_mm=22.0",
                              "--set", "growth.duration_s=0.02", "--set", "output.times_s=[0.0, 0.02]"},
                             {"ROOTDEM_PYTHON=true"});
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_EQ(last_line(r.output).rfind("rootdem: inconclusive: ", 0), 0u) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "report.json"));
  fs::remove_all(dir);
}

}  // namespace rootdem
