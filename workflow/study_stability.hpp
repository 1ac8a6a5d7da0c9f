#pragma once
// `rootdem study stability`: (a) the measured blow-up dt of every damping/integration variant on a
// small bed with the paper's three sizes, against the predicted critical step; (b) how the image
// analysis degrades (workflow/study_degradation.hpp). Writes stability.json, CSVs and charts into out.
#include "workflow/study_options.hpp"

namespace rootdem::workflow {

void run_stability_study(const StudyOptions& options);

}  // namespace rootdem::workflow
