#include "workflow/penetration_trend.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/line_fit.hpp"
#include "workflow/ensemble_stats.hpp"

namespace rootdem::workflow {

double penetration_fit_start_mm(double diameter_mm) { return std::max(10.0, 3.0 * diameter_mm); }

std::optional<DepthTrend> tip_force_trend(const std::vector<PenetrationRow>& rows, double from_mm) {
  std::vector<double> x, y;
  for (const auto& r : rows)
    if (r.tip_depth_mm >= from_mm) {
      x.push_back(r.tip_depth_mm);
      y.push_back(r.tip_force_N);
    }
  if (x.size() < 5) return std::nullopt;
  const analysis::LineFit f = analysis::fit_line(x, y);
  return DepthTrend{x.size(), f.slope, f.intercept, f.slope_standard_error, f.r_squared};
}

std::vector<std::pair<double, double>> depth_series(const std::vector<PenetrationRow>& rows, CurveQuantity q) {
  std::vector<std::pair<double, double>> out;
  for (const auto& r : rows)
    out.push_back({r.tip_depth_mm, q == CurveQuantity::shaft_force ? r.shaft_force_N : r.tip_force_N});
  return out;
}

EnsembleCurve ensemble_curve(const std::vector<std::vector<std::pair<double, double>>>& runs, double step_mm,
                             double max_depth_mm) {
  EnsembleCurve c;
  c.step_mm = step_mm;
  if (runs.empty() || step_mm <= 0) return c;
  const auto bins = static_cast<std::size_t>(std::floor(max_depth_mm / step_mm)) + 1;
  // Per run, the mean of its rows in each bin.
  std::vector<std::vector<double>> sum(runs.size(), std::vector<double>(bins, 0.0));
  std::vector<std::vector<int>> count(runs.size(), std::vector<int>(bins, 0));
  for (std::size_t k = 0; k < runs.size(); ++k)
    for (const auto& [d, v] : runs[k]) {
      if (!std::isfinite(d) || !std::isfinite(v) || d < -0.5 * step_mm) continue;
      const auto b = static_cast<std::size_t>(std::floor(d / step_mm + 0.5));
      if (b >= bins) continue;
      sum[k][b] += v;
      ++count[k][b];
    }
  for (std::size_t b = 0; b < bins; ++b) {
    std::vector<double> at;
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (count[k][b] > 0) at.push_back(sum[k][b] / count[k][b]);
    if (at.size() != runs.size()) continue;
    const MeanCi m = mean_ci(at);
    c.depth_mm.push_back(double(b) * step_mm);
    c.mean.push_back(m.mean);
    c.low.push_back(m.has_ci() ? m.low() : m.mean);
    c.high.push_back(m.has_ci() ? m.high() : m.mean);
    c.runs.push_back(at.size());
  }
  return c;
}

ForceDepth depth_reaching(const EnsembleCurve& c, double force_N) {
  ForceDepth f;
  f.force_N = force_N;
  const auto first = [&](const std::vector<double>& v, double edge) -> std::optional<double> {
    for (std::size_t k = 0; k < v.size(); ++k)
      if (v[k] >= force_N) return c.depth_mm[k] + edge * c.step_mm;
    return std::nullopt;
  };
  f.earliest_mm = first(c.high, -0.5);
  f.mean_mm = first(c.mean, 0.0);
  f.latest_mm = first(c.low, +0.5);
  return f;
}

}  // namespace rootdem::workflow
