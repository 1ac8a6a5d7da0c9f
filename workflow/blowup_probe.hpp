#pragma once
// Where a scene's explicit integration actually fails: a fresh bed is dropped and settles for a
// fixed stretch of simulated time under the runtime guard (sim/runtime_guard.hpp), and the largest
// dt at which the guard stays silent is bisected. This measures what the stability prediction
// (sim/stability.hpp) only estimates: multiple contacts, friction and the guard's own thresholds
// all take part.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace rootdem::workflow {

struct DropResult {
  bool tripped = false;       // the guard threw
  std::uint64_t steps = 0;    // steps taken (up to the trip)
  std::string message;        // the guard's message when it tripped
  double wall_time_s = 0;
};

// Places scene.soil.count disks in the generation box and steps them for `duration_s` of simulated
// time at scene.numerics.dt_s, checking the guard as a run does.
DropResult probe_drop(const SceneDef& scene, double duration_s);

struct BlowupSample {
  double dt_s = 0;
  bool tripped = false;
  std::uint64_t steps = 0;
  double wall_time_s = 0;
};

struct BlowupSearch {
  double stable_dt_s = 0;   // largest dt seen to run clean below the first failure
  double blowup_dt_s = 0;   // smallest dt seen to trip the guard (0: none in the scanned range)
  std::vector<BlowupSample> samples;  // every probe, in the order run
  double wall_time_s = 0;
};

// Scans the geometric grid `scan_dt_s` (increasing) for the first dt that trips the guard, then
// bisects (geometrically) between it and the last clean dt until they are within `rel_tol`.
BlowupSearch find_blowup_dt(SceneDef scene, const std::vector<double>& scan_dt_s, double duration_s,
                            double rel_tol);

}  // namespace rootdem::workflow
