#include "workflow/report_penetrometer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/penetrometer_io.hpp"
#include "workflow/printf_number.hpp"

namespace rootdem::workflow {

namespace {

// Mean of the values whose depth lies in [from, to]; none when no value does.
std::optional<double> mean_over(const std::vector<std::pair<double, double>>& depth_value, double from, double to) {
  double s = 0;
  std::size_t n = 0;
  for (const auto& [d, v] : depth_value)
    if (d >= from && d <= to) {
      s += v;
      ++n;
    }
  return n ? std::optional<double>(s / double(n)) : std::nullopt;
}

}  // namespace

std::vector<ProbeVariant> penetrometer_study() {
  return {
      {"1mm_mu0.5", "1 mm cone, μ 0.5 (wall), root speed", 1.0, 0.5, 1.0, 1.0, false, true},
      {"1mm_mu0.025", "1 mm cone, μ 0.025 (root), root speed", 1.0, 0.025, 1.0, 1.0, true, false},
      {"1mm_mu0.5_slow", "1 mm cone, μ 0.5, root speed / 10", 1.0, 0.5, 0.1, 0.5, false, false},
      {"10mm_mu0.5", "10 mm cone, μ 0.5, root speed", 10.0, 0.5, 1.0, 1.0, false, false},
  };
}

std::vector<std::string> probe_overrides(const ProbeVariant& v, double speed_mm_s, double max_depth_mm) {
  return {"scene.kind=\"penetrometer\"", "penetrometer.diameter_mm=" + printf_number("%g", v.diameter_mm),
          "penetrometer.mu=" + printf_number("%g", v.mu),
          "penetrometer.speed_mm_s=" + printf_number("%g", speed_mm_s * v.speed_factor),
          "penetrometer.max_depth_mm=" + printf_number("%g", max_depth_mm * v.depth_factor)};
}

std::optional<double> mean_tip_speed_mm_s(const std::vector<EnsembleRun>& runs) {
  double s = 0;
  std::size_t n = 0;
  for (const auto& r : runs) {
    if (!r.ok || r.timeseries.size() < 2) continue;
    const auto& a = r.timeseries.front();
    const auto& b = r.timeseries.back();
    if (b.t_sim_s <= a.t_sim_s) continue;
    s += (b.tip_depth_mm - a.tip_depth_mm) / (b.t_sim_s - a.t_sim_s);
    ++n;
  }
  if (!n || s / double(n) <= 0) return std::nullopt;
  return std::max(10.0, 10.0 * std::round(s / double(n) / 10.0));
}

double growth_spring_max_force_N(const RootDef& r) {
  return r.max_virtual_spring_kn_N_m * (r.spring_natural_length_m - r.precompressed_length_m);
}

double growth_spring_end_force_N(const RootDef& r) {
  return r.max_virtual_spring_kn_N_m * (r.spring_natural_length_m - r.extended_length_m);
}

double stall_window_s(const RootDef& r) {
  int stiffenings = 0;
  for (double k = r.virtual_spring_kn_N_m; k < r.max_virtual_spring_kn_N_m && r.stiffening_factor > 1; k *= r.stiffening_factor)
    ++stiffenings;
  return double(stiffenings + 1) * r.stall_time_s;
}

std::optional<double> first_stall_depth_mm(const std::vector<TimeseriesSample>& rows, double window_s, double min_growth_mm) {
  std::size_t j = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (j < i) j = i;
    while (j < rows.size() && rows[j].t_sim_s < rows[i].t_sim_s + window_s - 1e-9) ++j;
    if (j == rows.size()) break;  // no full window left
    if (rows[j].root_length_mm - rows[i].root_length_mm < min_growth_mm) return rows[i].tip_depth_mm;
  }
  return std::nullopt;
}

ProbeResult probe_result(const ProbeVariant& v, double speed_mm_s, const Ensemble& e, double max_depth_mm) {
  ProbeResult p;
  p.variant = v;
  p.speed_mm_s = speed_mm_s * v.speed_factor;
  p.planned = e.runs.size();
  std::vector<std::vector<std::pair<double, double>>> tip, shaft;
  const double from = penetration_fit_start_mm(v.diameter_mm);
  for (const EnsembleRun& r : e.runs) {
    if (!r.ok) {
      ++p.failed;
      continue;
    }
    std::vector<PenetrationRow> rows = read_penetration_csv(r.dir / "penetration.csv");
    if (const auto t = tip_force_trend(rows, from)) p.slopes_N_per_mm.push_back(t->slope_N_per_mm);
    tip.push_back(depth_series(rows, CurveQuantity::tip_force));
    shaft.push_back(depth_series(rows, CurveQuantity::shaft_force));
    p.seeds.push_back(r.seed);
    p.runs.push_back(std::move(rows));
  }
  const double step = std::max(2.0, v.diameter_mm);
  p.tip = ensemble_curve(tip, step, max_depth_mm);
  p.shaft = ensemble_curve(shaft, step, max_depth_mm);
  return p;
}

Check probe_trend_check(const ProbeResult& p) {
  Check c = ci_above("penetrometer_" + p.variant.name + "_resistance_rises_with_depth", CheckKind::validation,
                     "per-run least-squares slope of the probe's tip resistance against depth from " +
                         printf_number("%g", penetration_fit_start_mm(p.variant.diameter_mm)) + " mm down (" +
                         p.variant.label + ", " + printf_number("%.0f", p.speed_mm_s) +
                         " mm/s), N/mm; the 95 % CI of the mean slope must lie above 0 "
                         "(a penetrometer's resistance grows with depth past a short transient)",
                     mean_ci(p.slopes_N_per_mm), 0.0);
  c.negative_control = kControlPenetrometerTrend;
  nlohmann::json per_run = nlohmann::json::array();
  for (std::size_t k = 0; k < p.slopes_N_per_mm.size() && k < p.seeds.size(); ++k)
    per_run.push_back({{"seed", p.seeds[k]}, {"slope_N_per_mm", p.slopes_N_per_mm[k]}});
  c.details = {{"per_run", per_run}, {"speed_mm_s", p.speed_mm_s}, {"diameter_mm", p.variant.diameter_mm}, {"mu", p.variant.mu}};
  if (p.failed > 0)
    c = inconclusive(std::move(c), std::to_string(p.failed) + " of " + std::to_string(p.planned) + " probe runs ended early");
  return c;
}

Check stall_prediction_check(const ForceDepth& reach, double curve_max_mm, const std::vector<RootAdvance>& roots) {
  std::size_t contradictions = 0;
  nlohmann::json rows = nlohmann::json::array();
  for (const RootAdvance& r : roots) {
    nlohmann::json row = {{"seed", r.seed}, {"max_tip_depth_mm", r.max_tip_depth_mm}};
    row["first_stall_depth_mm"] = r.first_stall_depth_mm ? nlohmann::json(*r.first_stall_depth_mm) : nlohmann::json(nullptr);
    std::string why;
    if (r.first_stall_depth_mm) {
      const double s = *r.first_stall_depth_mm;
      const bool near_floor = s > r.floor_depth_mm - 5.0;
      const bool weaker = reach.earliest_mm ? s < *reach.earliest_mm : s <= curve_max_mm;
      if (weaker && !near_floor)
        why = "stalled at " + printf_number("%.1f", s) + " mm, where the soil resists less than the spring pushes";
    }
    if (why.empty() && reach.latest_mm && r.max_tip_depth_mm > *reach.latest_mm)
      why = "tip reached " + printf_number("%.1f", r.max_tip_depth_mm) + " mm, past " +
            printf_number("%.1f", *reach.latest_mm) + " mm where the soil resists more than the spring can push";
    row["contradicts"] = !why.empty();
    if (!why.empty()) {
      row["why"] = why;
      ++contradictions;
    }
    rows.push_back(row);
  }
  const auto depth = [](const std::optional<double>& d) { return d ? nlohmann::json(*d) : nlohmann::json(nullptr); };
  Check c = at_most("penetrometer_stall_depth_prediction", CheckKind::validation,
                    "root runs contradicting the prediction from the root-like probe (1 mm, the root's friction and "
                    "speed): the root must stall or turn where the probe's tip resistance reaches what the growth "
                    "spring still pushes at its stiffest when the element completes (k_max (L0 - d_e) = " +
                        printf_number("%.3f", reach.force_N) +
                        " N), and cannot stall where the resistance is below it; "
                        "prediction: between " +
                        (reach.earliest_mm ? printf_number("%.0f", *reach.earliest_mm) + " mm" : "beyond the curve") +
                        " and " +
                        (reach.latest_mm ? printf_number("%.0f", *reach.latest_mm) + " mm"
                                         : "beyond the curve (" + printf_number("%.0f", curve_max_mm) + " mm)") +
                        " deep",
                    double(contradictions), 0.0);
  c.n = roots.size();
  c.negative_control = kControlStallPrediction;
  c.details = {{"spring_force_N", reach.force_N}, {"earliest_depth_mm", depth(reach.earliest_mm)},
               {"mean_depth_mm", depth(reach.mean_mm)}, {"latest_depth_mm", depth(reach.latest_mm)},
               {"curve_max_depth_mm", curve_max_mm}, {"roots", rows}};
  if (roots.size() < kMinEnsembleRuns)
    c = inconclusive(std::move(c), std::to_string(roots.size()) + " root runs, " + std::to_string(kMinEnsembleRuns) + " needed");
  return c;
}

ResistanceRatio resistance_ratio(const ProbeResult& probe, const std::vector<EnsembleRun>& roots) {
  ResistanceRatio out;
  const double probe_from = penetration_fit_start_mm(probe.variant.diameter_mm);
  double lo = INFINITY, hi = 0;
  for (std::size_t k = 0; k < probe.runs.size(); ++k) {
    const auto root = std::find_if(roots.begin(), roots.end(), [&](const EnsembleRun& r) { return r.ok && r.seed == probe.seeds[k]; });
    if (root == roots.end() || root->timeseries.size() < 5) continue;
    std::vector<std::pair<double, double>> cap;
    double dmin = INFINITY, dmax = -INFINITY;
    for (const auto& row : root->timeseries) {
      if (row.t_sim_s <= 0) continue;
      cap.push_back({row.tip_depth_mm, row.cap_reaction_N});
      dmin = std::min(dmin, row.tip_depth_mm);
      dmax = std::max(dmax, row.tip_depth_mm);
    }
    double probe_max = 0;
    for (const auto& r : probe.runs[k]) probe_max = std::max(probe_max, r.tip_depth_mm);
    const double from = std::max(probe_from, dmin + 0.25 * (dmax - dmin));
    const double to = std::min(dmax, probe_max);
    if (to <= from) continue;
    const auto f = mean_over(depth_series(probe.runs[k], CurveQuantity::tip_force), from, to);
    const auto r = mean_over(cap, from, to);
    if (!f || !r || *r <= 0) continue;
    out.per_seed.push_back(*f / *r);
    lo = std::min(lo, from);
    hi = std::max(hi, to);
  }
  out.from_mm = std::isfinite(lo) ? lo : 0;
  out.to_mm = hi;
  out.stats = mean_ci(out.per_seed);
  return out;
}

}  // namespace rootdem::workflow
