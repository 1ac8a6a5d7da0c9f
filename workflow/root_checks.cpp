#include "workflow/root_checks.hpp"

#include <algorithm>
#include <cstdio>

#include "workflow/printf_number.hpp"

namespace rootdem::workflow {

namespace {

// Why a requested case cannot decide: runs that ended early.
std::optional<std::string> ended_early(const RootCase& c) {
  std::size_t failed = 0;
  for (const auto& r : c.runs) failed += r.finished ? 0 : 1;
  if (failed == 0) return std::nullopt;
  return std::to_string(failed) + " of " + std::to_string(c.runs.size()) + " runs of the " + c.name +
         " case ended early (see their summary.json): the survivors cannot stand for the ensemble";
}

// The check as built, unless the case was not run, ended early, or the quantity is calibrated.
Check settle(Check c, const RootCase& rc, const std::string& quantity) {
  if (!rc.requested) return not_requested(std::move(c), rc.name + " case not run (--cases)");
  if (rc.calibrated_quantities.count(quantity)) {
    c.kind = CheckKind::calibrated;
    c.rule = Rule::target;
    c.description += " [a free constant of the scene was tuned on " + quantity + ": shown, not validated]";
    return c;
  }
  if (auto why = ended_early(rc)) return inconclusive(std::move(c), *why);
  return c;
}

nlohmann::json run_values(const std::vector<std::pair<std::uint64_t, double>>& v) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& [seed, x] : v) j.push_back({{"seed", seed}, {"value", x}});
  return j;
}

void add_not_a_line(CheckList& checks, const RootCase& c, double paper) {
  std::vector<double> root, line;
  std::vector<std::pair<std::uint64_t, double>> per_run;
  for (const auto& r : c.runs)
    if (r.finished && r.d_root && r.d_line) {
      root.push_back(*r.d_root);
      line.push_back(*r.d_line);
      per_run.push_back({r.seed, *r.d_root - *r.d_line});
    }
  const MeanCi m = paired_difference_ci(root, line);
  Check k = ci_above(c.name + "_root_is_not_a_line",  CheckKind::validation,
                     "D of the final root minus D of its straight counterpart (same disks on a line of the same length, "
                     "same render, mask, thinning and box count), paired per run; the 95 % CI of the mean difference must "
                     "lie above 0 (the root's shape is not a line's). Paper D shown beside, not compared.",
                     m, 0.0);
  k.paper = paper;
  k.negative_control = kControlNotALine;
  k.details = {{"per_run_difference", run_values(per_run)}, {"root_d", to_json(mean_ci(root), root)},
               {"line_d", to_json(mean_ci(line), line)}};
  checks.add(settle(std::move(k), c, "fractal_dimension"));
}

void add_cap_trend(CheckList& checks, const RootCase& c) {
  std::vector<double> slopes;
  std::vector<std::pair<std::uint64_t, double>> per_run;
  for (const auto& r : c.runs)
    if (r.finished && r.cap_slope_N_per_mm) {
      slopes.push_back(*r.cap_slope_N_per_mm);
      per_run.push_back({r.seed, *r.cap_slope_N_per_mm});
    }
  Check k = ci_above(c.name + "_cap_reaction_rises_with_depth", CheckKind::validation,
                     "per-run least-squares slope of the root-cap reaction against tip depth past the first quarter of "
                     "the depth range (the entry transient), N/mm; the 95 % CI of the mean slope must lie above 0 "
                     "(Fig. 10: rising on average with depth)",
                     mean_ci(slopes), 0.0);
  k.negative_control = kControlCapTrend;
  k.details = {{"per_run_slope_N_per_mm", run_values(per_run)}};
  checks.add(settle(std::move(k), c, "cap_reaction_N"));
}

nlohmann::json window_rows(const std::vector<RootRun>& runs, std::vector<double>& ratios) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : runs) {
    if (!r.finished) continue;
    nlohmann::json row = {{"seed", r.seed}, {"measured", r.windows.measured}};
    if (r.windows.measured) {
      ratios.push_back(r.windows.log_ratio());
      row.update({{"window_mm", r.windows.window_mm}, {"tortuosity_top", r.windows.tortuosity_top},
                  {"tortuosity_bottom", r.windows.tortuosity_bottom}, {"log_ratio", r.windows.log_ratio()}});
    } else {
      row["why"] = r.windows.why;
    }
    rows.push_back(row);
  }
  return rows;
}

void add_meander(CheckList& checks, const RootCase& c) {
  std::vector<double> layered, uniform;
  const nlohmann::json rows = window_rows(c.runs, layered);
  const nlohmann::json reference = window_rows(c.reference, uniform);
  Check k =
      ci_above("two_layer_bottom_meanders_more", CheckKind::validation,
               "ln(tortuosity below / above the interface) over two arc windows of equal length meeting where the "
               "root first crosses it (the initial chain left out; each window as long as the shorter side, at "
               "least " +
                   printf_number("%.0f", kMinLayerWindow_mm) +
                   " mm), paired per run; its ensemble mean minus the "
                   "same measure of the uniform case's roots at the same depth, Welch 95 % CI above 0 (paper: more "
                   "meandering in the hard bottom layer than in the uniform density case)",
               welch_difference_ci(layered, uniform), 0.0, 0);
  k.n = layered.size();
  k.negative_control = kControlMeander;
  const MeanCi own = mean_ci(layered), ref = mean_ci(uniform);
  k.details = {{"two_layer_runs", rows}, {"uniform_reference_runs", reference},
               {"two_layer_log_ratio", to_json(own, layered)}, {"uniform_log_ratio", to_json(ref, uniform)}};
  if (!c.reference_run) {
    k = inconclusive(std::move(k), "needs the uniform case as its reference (--cases)");
  } else if (layered.size() < kMinEnsembleRuns || uniform.size() < kMinEnsembleRuns) {
    k = inconclusive(std::move(k), std::to_string(layered.size()) + " two-layer and " + std::to_string(uniform.size()) +
                                       " uniform runs give windows, " + std::to_string(kMinEnsembleRuns) +
                                       " of each needed (a root that did not reach " +
                                       printf_number("%.0f", kMinLayerWindow_mm) +
                                       " mm past the interface gives none: see details)");
  }
  checks.add(settle(std::move(k), c, "layer_tortuosity_ratio"));
}

}  // namespace

MeanCi layer_dimension_difference(const RootCase& c) {
  std::vector<double> bottom, top;
  for (const auto& r : c.runs)
    if (r.finished && r.d_top && r.d_bottom) {
      bottom.push_back(*r.d_bottom);
      top.push_back(*r.d_top);
    }
  return paired_difference_ci(bottom, top);
}

void add_root_checks(CheckList& checks, const std::vector<RootCase>& cases) {
  for (const RootCase& c : cases) {
    add_not_a_line(checks, c, c.layered ? kPaperWholeD : kPaperUniformD);
    add_cap_trend(checks, c);
    if (c.layered) add_meander(checks, c);
  }
}

}  // namespace rootdem::workflow
