#pragma once
// `rootdem study speed-accuracy`: wall time against error for the simulation and analysis knobs,
// the Pareto front and where the shipped defaults sit on it.
#include "workflow/study_stability.hpp"

namespace rootdem::workflow {

void run_speed_accuracy_study(const StudyOptions& options);

}  // namespace rootdem::workflow
