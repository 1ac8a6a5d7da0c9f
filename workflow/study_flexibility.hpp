#pragma once
// `rootdem study flexibility`: the root's tip force, tortuosity and fractal dimension against its
// bending stiffness EI, over ensembles of packings, and an exponential fit of the tip force against
// a dimensionless flexibility — the trend Fakih, Delenne, Radjai & Fourcaud (Phys. Rev. E 99,
// 042903, 2019) report for a flexible self-elongating root in a granular bed: the mean force on the
// tip declines exponentially with flexibility, the stiff limit giving the soil's hardness.
// Writes flexibility.json, flexibility_runs.csv, flexibility_points.csv and flexibility.png.
#include "workflow/flexibility_fit.hpp"
#include "workflow/study_stability.hpp"

namespace rootdem::workflow {

void run_flexibility_study(const StudyOptions& options);

}  // namespace rootdem::workflow
