#pragma once
// The report's validation checks on the simulated roots, each decided on its ensemble's 95 %
// confidence interval and each with a negative control in the test suite (label `ensemble`):
//  – <case>_root_is_not_a_line: D of the root minus D of its straight counterpart (the same disks
//    on a line of the same length, through the same render → mask → thin → box count), paired per
//    run, CI above 0. The paper's D is shown beside ours, not compared: a D near 1 cannot be told
//    from the box counter's own error by a tolerance around it.
//  – <case>_cap_reaction_rises_with_depth: per-run least-squares slope of the cap reaction against
//    tip depth past the entry transient, CI of the mean slope above 0 (Fig. 10).
//  – two_layer_bottom_meanders_more: ln(tortuosity below / above) over equal-length arc windows on
//    each side of the interface, the initial chain left out, paired per run; minus the same
//    measure of the uniform case's roots at the same depth (the paper: "more remarkable meandering
//    than in the uniform density case"; and in uniform soil the deeper window meanders more too, so
//    the layer effect is the difference); Welch 95 % CI above 0.
// A case not run gives not-requested checks; a case with a run that ended early, or with fewer
// than three runs giving a value, gives inconclusive ones.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "workflow/report_checks.hpp"
#include "workflow/root_geometry.hpp"

namespace rootdem::workflow {

// The paper's box-counting dimensions (Results 2 and Discussion 3.1).
inline constexpr double kPaperUniformD = 1.0154;
inline constexpr double kPaperExperimentD = 0.9901;
inline constexpr double kPaperTopD = 1.0666, kPaperBottomD = 1.0530, kPaperWholeD = 1.0161;

// One run of a root case as the checks see it.
struct RootRun {
  std::string id;
  std::uint64_t seed = 0;
  std::string status;            // summary.json: ok, stalled, failed
  bool finished = false;         // ok or stalled
  std::optional<double> d_root, d_line;    // whole root and its straight counterpart
  std::optional<double> d_top, d_bottom;   // parts above / below the interface (>= 20 mm long)
  std::optional<double> cap_slope_N_per_mm;
  LayerWindows windows;          // layered soils
  std::optional<double> interface_depth_mm;
};

struct RootCase {
  std::string name;              // uniform, two_layer
  bool requested = true;
  bool layered = false;
  std::vector<RootRun> runs;
  // Layered cases: the uniform case's runs measured with windows at this case's interface depth
  // (the reference of the meander check); empty when the uniform case was not run.
  std::vector<RootRun> reference;
  bool reference_run = false;
  // Quantities the scene's calibration table names ("fractal_dimension", "tip_depth_mm", …): a
  // check built on one of them is shown as calibrated, not validated.
  std::set<std::string> calibrated_quantities;
};

// Names of the negative controls in tests/app/test_report_controls.cpp, quoted by each check.
inline constexpr const char* kControlNotALine =
    "Controls.RootWithoutSoilContactsIsALine (root–soil contacts off: a straight root must fail)";
inline constexpr const char* kControlCapTrend =
    "Controls.CapReactionWithoutGravityHasNoTrend (gravity off after consolidation: must fail)";
inline constexpr const char* kControlMeander =
    "Controls.OneDensityHasNoLayerDifference (both layers 2.0 g/cm³: must fail)";
inline constexpr const char* kControlCapTrendPositive = "Controls.CapReactionRisesInABedHeavierWithDepth (must pass)";

void add_root_checks(CheckList& checks, const std::vector<RootCase>& cases);

// Mean and CI of the paired bottom − top D over the runs that have both (shown beside the
// paper's 1.0530 − 1.0666, which sits oddly with its "meanders more in the bottom layer").
MeanCi layer_dimension_difference(const RootCase& c);

}  // namespace rootdem::workflow
