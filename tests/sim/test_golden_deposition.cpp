// A golden 200-disk deposition: the paper's laws, three radii, random placement from a fixed seed,
// 0.1 s of settling. The final state's hash is stored; any change to the arithmetic of the engine
// shows up here. The same hash is required with one and two threads (results do not depend on
// the thread count) and in the sanitizer build (floating-point contraction is off), also when the
// OpenMP runtime hands the world fewer threads than it asks for (OMP_THREAD_LIMIT, OMP_DYNAMIC).
#include <gtest/gtest.h>
#include <omp.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstring>
#include <string>
#include <vector>

#include "sim/soil_generation.hpp"
#include "sim/world.hpp"
#include "tests/sim/sim_scenes.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

constexpr std::uint64_t kGoldenHash = 0x33e08c361f87b3e9ull;  // Debian 12 g++ 12, x86-64-v3 and default ISA

std::uint64_t deposit(int threads) {
  SceneDef scene = test::dropped_bed(200, DampingRule::PairCritical);
  scene.seed = 4711;
  scene.numerics.sort_every_rebuilds = 5;
  scene.numerics.parallel_min_elements = 0;  // share even this small bed between the threads
  scene.numerics.threads = static_cast<std::uint32_t>(threads);
  World world(scene);
  place_soil(world, scene, {});
  for (int k = 0; k < 4000; ++k) world.step();
  return test::state_hash(world);
}

// Runs this test program's `test_name` in a child process with `env` added to the environment
// (OpenMP reads OMP_THREAD_LIMIT and OMP_DYNAMIC once, at start-up); returns its exit status.
int run_self_with(const std::string& test_name, const std::string& env) {
  std::vector<std::string> env_store{env};
  const std::string key = env.substr(0, env.find('=') + 1);
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, key.c_str(), key.size()) != 0) env_store.emplace_back(*e);
  std::vector<std::string> arg_store{"/proc/self/exe", "--gtest_filter=" + test_name};
  std::vector<char*> argv, envp;
  for (auto& a : arg_store) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (auto& e : env_store) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), envp.data()) != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(GoldenDeposition, MatchesStoredStateHash) {
  const std::uint64_t h = deposit(1);
  EXPECT_EQ(h, kGoldenHash) << std::hex << "state hash 0x" << h;
}

TEST(GoldenDeposition, IndependentOfThreadCount) { EXPECT_EQ(deposit(1), deposit(2)); }

// Two threads asked for, however many the runtime grants.
TEST(GoldenDeposition, MatchesStoredStateHashAskingForTwoThreads) {
  const std::uint64_t h = deposit(2);
  EXPECT_EQ(h, kGoldenHash) << std::hex << "state hash 0x" << h << " with " << std::dec << omp_get_thread_limit()
                            << " threads allowed, dynamic " << omp_get_dynamic();
}

TEST(GoldenDeposition, MatchesStoredStateHashUnderThreadLimitAndDynamicThreads) {
  const std::string two = "GoldenDeposition.MatchesStoredStateHashAskingForTwoThreads";
  EXPECT_EQ(run_self_with(two, "OMP_THREAD_LIMIT=1"), 0) << "OMP_THREAD_LIMIT=1";
  EXPECT_EQ(run_self_with(two, "OMP_DYNAMIC=true"), 0) << "OMP_DYNAMIC=true";
}

}  // namespace rootdem
