#include "workflow/report_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rootdem::workflow {

namespace {

Check base(std::string name, CheckKind kind, Rule rule, std::string description) {
  Check c;
  c.name = std::move(name);
  c.kind = kind;
  c.rule = rule;
  c.description = std::move(description);
  return c;
}

// An ensemble estimate: mean, interval and count, or the reason it cannot decide.
std::optional<std::string> fill_from(Check& c, const MeanCi& m, std::size_t min_n) {
  c.n = m.n;
  if (m.n > 0) c.value = m.mean;
  if (m.has_ci() && std::isfinite(m.low()) && std::isfinite(m.high())) c.ci95 = std::array<double, 2>{m.low(), m.high()};
  if (m.n < min_n)
    return std::to_string(m.n) + " run" + (m.n == 1 ? "" : "s") + " give the value, " + std::to_string(min_n) +
           " needed for a 95 % interval that can decide";
  if (!c.ci95) return std::string("no finite 95 % interval");
  return std::nullopt;
}

const char* comparison(Rule r) {
  switch (r) {
    case Rule::ci_above: return "ci95 low > expected";
    case Rule::ci_within: return "ci95 within expected ± tolerance";
    case Rule::within: return "value within expected ± tolerance";
    case Rule::at_most: return "value <= expected";
    case Rule::target: return "calibrated: value shown against its target, not decided";
  }
  return "";
}

}  // namespace

const char* to_string(CheckKind k) {
  switch (k) {
    case CheckKind::calibrated: return "calibrated";
    case CheckKind::validation: return "validation";
    case CheckKind::consistency: return "consistency";
  }
  return "";
}

const char* to_string(ReportVerdict v) {
  switch (v) {
    case ReportVerdict::passed: return "passed";
    case ReportVerdict::failed: return "failed";
    case ReportVerdict::inconclusive: return "inconclusive";
    case ReportVerdict::nothing_evaluated: return "nothing evaluated";
  }
  return "";
}

int exit_status(ReportVerdict v) {
  switch (v) {
    case ReportVerdict::passed: return 0;
    case ReportVerdict::failed: return 1;
    case ReportVerdict::inconclusive:
    case ReportVerdict::nothing_evaluated: return 5;
  }
  return 4;
}

std::optional<double> Check::margin() const {
  if (skipped() || kind == CheckKind::calibrated) return std::nullopt;
  switch (rule) {
    case Rule::ci_above:
      if (!ci95) return std::nullopt;
      return (*ci95)[0] - expected;
    case Rule::ci_within:
      if (!ci95) return std::nullopt;
      return std::min(expected + tolerance - (*ci95)[1], (*ci95)[0] - (expected - tolerance));
    case Rule::within:
      if (!value || !std::isfinite(*value)) return std::nullopt;
      return tolerance - std::fabs(*value - expected);
    case Rule::at_most:
      if (!value || !std::isfinite(*value)) return std::nullopt;
      return expected - *value;
    case Rule::target: return std::nullopt;
  }
  return std::nullopt;
}

std::optional<bool> Check::passed() const {
  if (skipped() || kind == CheckKind::calibrated || rule == Rule::target) return std::nullopt;
  const auto m = margin();
  if (!m) return false;  // evaluated, but nothing to decide on: a failure, never a pass
  // ci_above is strict (an interval touching the bound does not lie above it); the others admit
  // the edge of their range.
  return rule == Rule::ci_above ? *m > 0 : *m >= 0;
}

Check ci_above(std::string name, CheckKind kind, std::string description, const MeanCi& m, double bound,
               std::size_t min_n) {
  Check c = base(std::move(name), kind, Rule::ci_above, std::move(description));
  c.expected = bound;
  if (auto why = fill_from(c, m, min_n)) return inconclusive(std::move(c), *why);
  return c;
}

Check ci_within(std::string name, CheckKind kind, std::string description, const MeanCi& m, double expected,
                double tolerance, std::size_t min_n) {
  Check c = base(std::move(name), kind, Rule::ci_within, std::move(description));
  c.expected = expected;
  c.tolerance = tolerance;
  if (auto why = fill_from(c, m, min_n)) return inconclusive(std::move(c), *why);
  return c;
}

Check within(std::string name, CheckKind kind, std::string description, std::optional<double> value, double expected,
             double tolerance) {
  Check c = base(std::move(name), kind, Rule::within, std::move(description));
  c.value = value;
  c.expected = expected;
  c.tolerance = tolerance;
  return c;
}

Check at_most(std::string name, CheckKind kind, std::string description, std::optional<double> value, double bound) {
  Check c = base(std::move(name), kind, Rule::at_most, std::move(description));
  c.value = value;
  c.expected = bound;
  return c;
}

Check calibrated(std::string name, std::string description, const MeanCi& m, std::array<double, 2> target) {
  Check c = base(std::move(name), CheckKind::calibrated, Rule::target, std::move(description));
  c.target = target;
  c.expected = 0.5 * (target[0] + target[1]);
  c.tolerance = 0.5 * (target[1] - target[0]);
  fill_from(c, m, 1);
  if (m.n == 0) return inconclusive(std::move(c), "no finished run gives the value");
  return c;
}

Check inconclusive(Check c, std::string reason) {
  c.skip = SkipKind::inconclusive;
  c.skip_reason = std::move(reason);
  return c;
}

Check not_requested(Check c, std::string reason) {
  c.skip = SkipKind::not_requested;
  c.skip_reason = std::move(reason);
  return c;
}

CheckList::CheckList(std::vector<std::string> skip) : skip_(std::move(skip)) {}

void CheckList::add(Check c) {
  const bool all = std::find(skip_.begin(), skip_.end(), "all") != skip_.end();
  if (!c.skipped() && (all || std::find(skip_.begin(), skip_.end(), c.name) != skip_.end()))
    c = not_requested(std::move(c), "left out by --skip-check");
  checks_.push_back(std::move(c));
}

Check* CheckList::find(const std::string& name) {
  const auto it = std::find_if(checks_.begin(), checks_.end(), [&](const Check& c) { return c.name == name; });
  return it == checks_.end() ? nullptr : &*it;
}

std::size_t CheckList::passed() const {
  return static_cast<std::size_t>(std::count_if(checks_.begin(), checks_.end(), [](const Check& c) {
    const auto p = c.passed();
    return p && *p;
  }));
}

std::size_t CheckList::failed() const {
  return static_cast<std::size_t>(std::count_if(checks_.begin(), checks_.end(), [](const Check& c) {
    const auto p = c.passed();
    return p && !*p;
  }));
}

std::size_t CheckList::skipped() const {
  return static_cast<std::size_t>(std::count_if(checks_.begin(), checks_.end(), [](const Check& c) { return c.skipped(); }));
}

std::size_t CheckList::inconclusive() const {
  return static_cast<std::size_t>(
      std::count_if(checks_.begin(), checks_.end(), [](const Check& c) { return c.skip == SkipKind::inconclusive; }));
}

std::size_t CheckList::calibrated() const {
  return static_cast<std::size_t>(std::count_if(checks_.begin(), checks_.end(), [](const Check& c) {
    return c.kind == CheckKind::calibrated && !c.skipped();
  }));
}

ReportVerdict CheckList::verdict() const {
  if (failed() > 0) return ReportVerdict::failed;
  const bool any_validation = std::any_of(checks_.begin(), checks_.end(), [](const Check& c) {
    return c.kind == CheckKind::validation && c.passed().has_value();
  });
  if (!any_validation) return ReportVerdict::nothing_evaluated;
  if (inconclusive() > 0) return ReportVerdict::inconclusive;
  return ReportVerdict::passed;
}

std::string CheckList::summary_line() const {
  char buf[320];
  const ReportVerdict v = verdict();
  const char* head = v == ReportVerdict::passed           ? "all evaluated checks passed"
                     : v == ReportVerdict::failed         ? "CHECKS FAILED"
                     : v == ReportVerdict::inconclusive   ? "INCONCLUSIVE"
                                                          : "NOTHING EVALUATED";
  std::snprintf(buf, sizeof buf, "%s: %zu passed, %zu failed of %zu evaluated; %zu skipped (%zu inconclusive); %zu calibrated shown",
                head, passed(), failed(), evaluated(), skipped(), inconclusive(), calibrated());
  return buf;
}

nlohmann::json CheckList::to_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (const Check& c : checks_) {
    nlohmann::json j;
    j["name"] = c.name;
    j["kind"] = to_string(c.kind);
    j["description"] = c.description;
    j["value"] = c.value ? finite_or_null(*c.value) : nlohmann::json(nullptr);
    j["ci95"] = c.ci95 ? nlohmann::json::array({(*c.ci95)[0], (*c.ci95)[1]}) : nlohmann::json(nullptr);
    j["n"] = c.n;
    j["expected"] = finite_or_null(c.expected);
    j["tolerance"] = finite_or_null(c.tolerance);
    j["comparison"] = comparison(c.rule);
    const auto m = c.margin();
    j["margin"] = m ? finite_or_null(*m) : nlohmann::json(nullptr);
    const auto p = c.passed();
    j["passed"] = p ? nlohmann::json(*p) : nlohmann::json(nullptr);
    j["skipped"] = c.skipped();
    j["inconclusive"] = c.skip == SkipKind::inconclusive;
    if (c.skipped()) j["skip_reason"] = c.skip_reason;
    if (c.target) j["target"] = {(*c.target)[0], (*c.target)[1]};
    if (c.paper) j["paper"] = *c.paper;
    if (!c.negative_control.empty()) j["negative_control"] = c.negative_control;
    if (!c.details.empty()) j["details"] = c.details;
    list.push_back(j);
  }
  return list;
}

}  // namespace rootdem::workflow
