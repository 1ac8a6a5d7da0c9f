// The sweep's core sharing, by replaying schedules: runs of known work on a machine whose runs
// speed up linearly with their threads, events at each run's end, the runner's two decisions
// (share_cores, longest_first) applied at every event. Decisions, not timing.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "workflow/sweep_runner_cores.hpp"

namespace rootdem::workflow {

namespace {

struct Replay {
  double makespan = 0;
  int max_threads_in_use = 0;
};

// `work` in seconds on one thread per run, `jobs` runs at once, `cores` cores; a run on t threads
// goes 1 + efficiency·(t − 1) times as fast. adaptive: threads re-shared at every event (the
// runner's policy); otherwise each run keeps cores / jobs threads for its whole life (the old one).
Replay replay(std::vector<double> work, int cores, int jobs, bool adaptive, double efficiency = 1.0) {
  struct Going {
    double left;
    int threads;
  };
  std::vector<Going> going;
  std::size_t next = 0;
  double t = 0;
  Replay r;
  while (next < work.size() || !going.empty()) {
    while (next < work.size() && static_cast<int>(going.size()) < jobs) going.push_back({work[next++], 0});
    const std::vector<int> share = share_cores(cores, going.size());
    int in_use = 0;
    for (std::size_t k = 0; k < going.size(); ++k) {
      if (adaptive || going[k].threads == 0) going[k].threads = adaptive ? share[k] : std::max(1, cores / jobs);
      in_use += going[k].threads;
    }
    r.max_threads_in_use = std::max(r.max_threads_in_use, in_use);
    // Oversubscribed cores are time-sliced: each run progresses at threads × min(1, cores / in use).
    const double slice = std::min(1.0, double(cores) / double(in_use));
    auto speed = [&](const Going& g) { return (1.0 + efficiency * (g.threads - 1)) * slice; };
    double dt = std::numeric_limits<double>::infinity();
    for (const auto& g : going) dt = std::min(dt, g.left / speed(g));
    t += dt;
    for (auto& g : going) g.left -= dt * speed(g);
    going.erase(std::remove_if(going.begin(), going.end(), [](const Going& g) { return g.left <= 1e-12; }), going.end());
  }
  r.makespan = t;
  return r;
}

}  // namespace

TEST(SweepCores, SharesCoresEvenlyRemainderToTheEarliest) {
  EXPECT_EQ(share_cores(2, 1), (std::vector<int>{2}));
  EXPECT_EQ(share_cores(2, 2), (std::vector<int>{1, 1}));
  EXPECT_EQ(share_cores(5, 2), (std::vector<int>{3, 2}));
  EXPECT_EQ(share_cores(8, 3), (std::vector<int>{3, 3, 2}));
  EXPECT_EQ(share_cores(2, 3), (std::vector<int>{1, 1, 1}));  // never zero threads
  EXPECT_TRUE(share_cores(4, 0).empty());
  for (int cores = 1; cores <= 16; ++cores)
    for (std::size_t n = 1; n <= 8; ++n) {
      const auto s = share_cores(cores, n);
      int sum = 0;
      for (int v : s) sum += v;
      EXPECT_EQ(sum, std::max<int>(cores, static_cast<int>(n))) << cores << " cores, " << n << " runs";
    }
}

TEST(SweepCores, ThreeRunsOnTwoCoresTakeOneAndAHalfRuns) {
  // Three equal runs, two at a time: the third gets both cores once the first two are done.
  const Replay adaptive = replay({1, 1, 1}, 2, 2, true);
  EXPECT_NEAR(adaptive.makespan, 1.5, 1e-9);
  EXPECT_EQ(adaptive.max_threads_in_use, 2);
  // Negative control: the old policy (cores / jobs threads for the whole run) leaves a core idle.
  EXPECT_NEAR(replay({1, 1, 1}, 2, 2, false).makespan, 2.0, 1e-9);
  // Unequal runs: freed cores still go to the runs going; the makespan is the work over the cores.
  EXPECT_NEAR(replay({1.0, 0.6, 1.4}, 2, 2, true).makespan, 1.5, 1e-9);
  // With the measured two-thread speed-up (~1.8), 1 + 1/1.8 runs' time.
  EXPECT_NEAR(replay({1, 1, 1}, 2, 2, true, 0.8).makespan, 1.0 + 1.0 / 1.8, 1e-9);
}

TEST(SweepCores, LongestFirstPutsBedBuildersFirstAndKeepsPlanOrder) {
  EXPECT_EQ(longest_first({false, true, false, true}), (std::vector<std::size_t>{1, 3, 0, 2}));
  EXPECT_EQ(longest_first({false, false}), (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(longest_first({}).empty());
  // Why it matters: a long run (a bed to build) queued last ends alone, on threads that scale less
  // than linearly; queued first, the short runs fill the other core meanwhile.
  const double last = replay({1, 1, 1, 1, 4}, 2, 2, true, 0.8).makespan;
  const double first = replay({4, 1, 1, 1, 1}, 2, 2, true, 0.8).makespan;
  EXPECT_NEAR(first, 4.0, 1e-9);
  EXPECT_NEAR(last, 2.0 + 4.0 / 1.8, 1e-9);
}

}  // namespace rootdem::workflow
