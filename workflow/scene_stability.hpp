#pragma once
// The stability verdict shared by `check` and `simulate`: the scene's critical step and whether
// dt_s is within it.
#include <string>

#include "sim/scene.hpp"
#include "sim/stability.hpp"

namespace rootdem::workflow {

StabilityReport scene_stability(const SceneDef& scene);
// Throws InputError (one line: dt, critical step, the mode that sets it, allowed range) when the
// scene's dt_s exceeds its critical step.
void require_stable(const SceneDef& scene, const StabilityReport& report);
std::string describe_mode(const ModeLimit& m);
// How close the scene's steps come to their limits: the larger of dt_s over the bed's critical step
// (root held fixed) and the growth step over the growth phase's critical step (≤ 1: stable).
double step_ratio(const SceneDef& scene, const StabilityReport& report);

// The scene file's words for the integrator and the damping rule (`check`, `bench`).
const char* integrator_name(Integrator i);
const char* damping_name(DampingRule d);

}  // namespace rootdem::workflow
