#include "workflow/report_calibration.hpp"

#include <cmath>
#include <cstdio>

namespace rootdem::workflow {

namespace {

std::optional<double> timeseries_value(const std::vector<TimeseriesSample>& rows, const std::string& q, double t) {
  if (rows.empty() || rows.back().t_sim_s < t - 1e-9) return std::nullopt;
  const TimeseriesSample* best = &rows.front();
  for (const auto& r : rows)
    if (std::fabs(r.t_sim_s - t) < std::fabs(best->t_sim_s - t)) best = &r;
  if (q == "tip_depth_mm") return best->tip_depth_mm;
  if (q == "root_length_mm") return best->root_length_mm;
  if (q == "cap_reaction_N") return best->cap_reaction_N;
  if (q == "t_exp_h") return best->t_exp_h;
  return std::nullopt;
}

}  // namespace

std::optional<double> calibrated_quantity(const EnsembleRun& run, const CalibrationDef& e) {
  if (!run.ok) return std::nullopt;
  if (e.at_t_sim_s) return timeseries_value(run.timeseries, e.quantity, *e.at_t_sim_s);
  if (run.summary.contains(e.quantity) && run.summary[e.quantity].is_number()) return run.summary[e.quantity].get<double>();
  return std::nullopt;
}

std::string calibrated_check_name(const std::string& case_name, const CalibrationDef& e) {
  std::string name = case_name + "_calibrated_" + e.quantity;
  if (e.at_t_sim_s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "_at_%.2fs", *e.at_t_sim_s);
    name += buf;
  }
  return name;
}

void add_calibrated_checks(CheckList& checks, const std::string& case_name, bool requested,
                           const std::vector<CalibrationDef>& table, const std::vector<EnsembleRun>& runs) {
  // Constants tuned on the same quantity, time and target are one calibrated entry.
  std::vector<bool> done(table.size(), false);
  for (std::size_t k = 0; k < table.size(); ++k) {
    if (done[k]) continue;
    const CalibrationDef& e = table[k];
    std::vector<std::string> constants;
    for (std::size_t j = k; j < table.size(); ++j)
      if (!done[j] && table[j].quantity == e.quantity && table[j].at_t_sim_s == e.at_t_sim_s && table[j].target == e.target) {
        constants.push_back(table[j].constant);
        done[j] = true;
      }
    std::vector<double> v;
    nlohmann::json per_run = nlohmann::json::array();
    for (const auto& r : runs)
      if (auto x = calibrated_quantity(r, e)) {
        v.push_back(*x);
        per_run.push_back({{"seed", r.seed}, {"value", *x}});
      }
    std::string list;
    for (const auto& c : constants) list += (list.empty() ? "" : ", ") + c;
    std::string what = "the scene's " + list + (constants.size() > 1 ? " were" : " was") + " tuned so that the ensemble's " + e.quantity;
    if (e.at_t_sim_s) {
      char buf[48];
      std::snprintf(buf, sizeof buf, " at t_sim = %.2f s", *e.at_t_sim_s);
      what += buf;
    }
    what += " falls in its target: shown, not validated";
    std::string name = calibrated_check_name(case_name, e);
    if (checks.find(name)) name += "_" + std::to_string(k);
    Check c = calibrated(name, what, mean_ci(v), e.target);
    c.details = {{"constants", constants}, {"quantity", e.quantity}, {"per_run", per_run}};
    if (!requested) c = not_requested(std::move(c), case_name + " case not run (--cases)");
    checks.add(std::move(c));
  }
}

std::set<std::string> calibrated_quantities(const std::vector<CalibrationDef>& table) {
  std::set<std::string> q;
  for (const auto& e : table) q.insert(e.quantity);
  return q;
}

}  // namespace rootdem::workflow
