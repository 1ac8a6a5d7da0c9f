// A sweep waits for a dying run to let go of its directory (experiments/FAULTS.md): the wait ends
// when the holder is gone, and a holder that stays makes it give up after its limit.
#include <chrono>
#include <csignal>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "common/error.hpp"
#include "tests/support/lock_holder.hpp"
#include "tests/support/temp_dir.hpp"
#include "workflow/run_lock.hpp"

namespace rootdem::workflow {

namespace {

using Clock = std::chrono::steady_clock;

pid_t hold_run_lock(const std::filesystem::path& dir, int hold_ms) {
  return test::hold_lock_in_child(dir / kRunLockFile, hold_ms);
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

TEST(RunLock, AFreeDirectoryIsFreeAtOnce) {
  test::TempDir dir("runlock_free");
  const auto t0 = Clock::now();
  EXPECT_TRUE(wait_for_run_directory(dir.path(), std::chrono::seconds(5)));
  EXPECT_LT(seconds_since(t0), 1.0);
}

TEST(RunLock, WaitsUntilTheHolderIsGone) {
  test::TempDir dir("runlock_dying");
  const pid_t holder = hold_run_lock(dir.path(), 600);
  ASSERT_GT(holder, 0);
  EXPECT_THROW(lock_run_directory(dir.path()), EnvironmentError);  // what a run started now met
  const auto t0 = Clock::now();
  EXPECT_TRUE(wait_for_run_directory(dir.path(), std::chrono::seconds(20)));
  EXPECT_GT(seconds_since(t0), 0.2);
  ::waitpid(holder, nullptr, 0);
  EXPECT_NO_THROW(lock_run_directory(dir.path()));
}

TEST(RunLock, AHolderThatStaysIsWaitedForOnlyUpToTheLimit) {
  test::TempDir dir("runlock_live");
  const pid_t holder = hold_run_lock(dir.path(), 3000);
  ASSERT_GT(holder, 0);
  const auto t0 = Clock::now();
  EXPECT_FALSE(wait_for_run_directory(dir.path(), std::chrono::milliseconds(300)));
  EXPECT_LT(seconds_since(t0), 2.5);
  ::kill(holder, SIGKILL);
  ::waitpid(holder, nullptr, 0);
}

}  // namespace rootdem::workflow
