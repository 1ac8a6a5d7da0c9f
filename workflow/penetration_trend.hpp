#pragma once
// Reading penetrometer records: the depth trend of one run's tip resistance, the ensemble's mean
// curve with its 95 % band, and the depth at which that curve reaches a given force (the largest
// force a root's growth spring can give: where the root must stall or turn).
#include <optional>
#include <vector>

#include "sim/penetrometer_run.hpp"

namespace rootdem::workflow {

// The trend is fitted from this depth down: past the entry transient of a few probe diameters
// (Kang et al. 2018: linear in depth past a short transient), and at least 10 mm (ten grains).
double penetration_fit_start_mm(double diameter_mm);

struct DepthTrend {
  std::size_t rows = 0;
  double slope_N_per_mm = 0;   // tip force against tip depth, least squares
  double intercept_N = 0;
  double slope_se = 0;         // from the scatter (rows are serially correlated: indicative only)
  double r_squared = 0;
};
// None with fewer than 5 rows past `from_mm`.
std::optional<DepthTrend> tip_force_trend(const std::vector<PenetrationRow>& rows, double from_mm);

// Mean over runs of a quantity on a depth grid (bins of step_mm centred on the grid), with the
// Student-t 95 % band across runs; a bin needs every run to have a row in it.
struct EnsembleCurve {
  std::vector<double> depth_mm, mean, low, high;
  std::vector<std::size_t> runs;
  double step_mm = 0;  // bin width: the value at depth_mm[k] is the mean over depth_mm[k] ± step_mm / 2
};
enum class CurveQuantity { tip_force, shaft_force };
EnsembleCurve ensemble_curve(const std::vector<std::vector<std::pair<double, double>>>& runs_depth_value,
                             double step_mm, double max_depth_mm);
// (depth, value) pairs of a run's rows.
std::vector<std::pair<double, double>> depth_series(const std::vector<PenetrationRow>& rows, CurveQuantity q);

// Where the ensemble curve first reaches `force_N`: its upper band edge first (the shallowest the
// force can be reached), its mean, its lower edge (beyond which it is reached for sure). None
// where it is not reached within the curve. A bin's value is a mean over its whole width, so the
// curve cannot place the force more finely than one bin: the earliest depth is the shallow edge of
// the first bin whose upper band reaches the force, the latest the deep edge of the first bin whose
// lower band does, the mean that bin's centre.
struct ForceDepth {
  double force_N = 0;
  std::optional<double> earliest_mm, mean_mm, latest_mm;
};
ForceDepth depth_reaching(const EnsembleCurve& c, double force_N);

}  // namespace rootdem::workflow
