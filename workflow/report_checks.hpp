#pragma once
// The validation report's checks, in three kinds kept apart (DESIGN.md section 4):
//  - calibrated: a quantity a free constant of the scene was tuned on; shown with its target,
//    never passed or failed;
//  - validation: a quantity nothing was tuned on, against the paper or an independent reference;
//  - consistency: internal agreement (the photo pipeline against the exact mask).
// An ensemble check decides on the ensemble's 95 % confidence interval, not on its mean. A check
// that cannot be decided is skipped, says why, and is counted apart: either not requested (its
// case not run, --skip-check) or inconclusive (too few runs give the value, runs ended early).
// A skipped check is never a pass.
#include <array>
#include "common/json.hpp"
#include <optional>
#include <string>
#include <vector>

#include "workflow/ensemble_stats.hpp"

namespace rootdem::workflow {

enum class CheckKind { calibrated, validation, consistency };
const char* to_string(CheckKind k);

enum class Rule {
  ci_above,   // the 95 % CI of the estimate lies above `expected` (its low end > expected)
  ci_within,  // the 95 % CI lies inside expected ± tolerance (an equivalence test)
  within,     // one exact measurement: |value − expected| ≤ tolerance
  at_most,    // one count or measurement: value ≤ expected
  target,     // calibrated: shown against its target range only
};

enum class SkipKind { none, not_requested, inconclusive };

struct Check {
  std::string name;
  CheckKind kind = CheckKind::validation;
  Rule rule = Rule::ci_above;
  std::string description;       // what is compared, and where the bound comes from
  std::optional<double> value;   // the estimate (ensemble mean, paired mean difference, slope …)
  std::optional<std::array<double, 2>> ci95;
  std::size_t n = 0;             // runs behind the estimate (0 for a single measurement)
  double expected = 0;           // the bound, or the centre of the accepted range
  double tolerance = 0;          // half-width of the accepted range (0 for one-sided rules)
  std::optional<std::array<double, 2>> target;  // calibrated quantities: the tuning target
  std::optional<double> paper;   // the paper's value, shown beside ours, never compared
  std::string negative_control;  // the test in the suite this check must fail (and why)
  SkipKind skip = SkipKind::none;
  std::string skip_reason;
  nlohmann::json details = nlohmann::json::object();  // per-run values, windows, …

  bool skipped() const { return skip != SkipKind::none; }
  // null for calibrated and skipped checks.
  std::optional<bool> passed() const;
  // How far inside (> 0) or outside (< 0) the accepted region the decisive number lies: the CI's
  // low end above the bound, the value inside the tolerance …; none when not decided.
  std::optional<double> margin() const;
};

// Builders. An ensemble check with fewer than `min_n` values, or without an interval, comes out
// inconclusive with the count in its reason.
inline constexpr std::size_t kMinEnsembleRuns = 3;
Check ci_above(std::string name, CheckKind kind, std::string description, const MeanCi& m, double bound,
               std::size_t min_n = kMinEnsembleRuns);
Check ci_within(std::string name, CheckKind kind, std::string description, const MeanCi& m, double expected,
                double tolerance, std::size_t min_n = kMinEnsembleRuns);
Check within(std::string name, CheckKind kind, std::string description, std::optional<double> value, double expected,
             double tolerance);
Check at_most(std::string name, CheckKind kind, std::string description, std::optional<double> value, double bound);
// A calibrated quantity with its ensemble mean and interval (shown, never decided).
Check calibrated(std::string name, std::string description, const MeanCi& m, std::array<double, 2> target);

// `c` skipped, its verdict withheld and the reason kept.
Check inconclusive(Check c, std::string reason);
Check not_requested(Check c, std::string reason);

// What the report as a whole says, and the exit status that says it (the project's contract:
// 0 ok, 1 a check failed, 5 inconclusive — nothing evaluated, or a check could not be decided).
enum class ReportVerdict { passed, failed, inconclusive, nothing_evaluated };
const char* to_string(ReportVerdict v);
int exit_status(ReportVerdict v);

class CheckList {
 public:
  // --skip-check NAME|all: those checks are listed as not requested.
  explicit CheckList(std::vector<std::string> skip = {});
  void add(Check c);
  const std::vector<Check>& checks() const { return checks_; }
  Check* find(const std::string& name);

  std::size_t passed() const;
  std::size_t failed() const;
  std::size_t skipped() const;
  std::size_t inconclusive() const;
  std::size_t calibrated() const;
  std::size_t evaluated() const { return passed() + failed(); }
  ReportVerdict verdict() const;
  // e.g. "7 of 7 evaluated checks passed; 2 skipped (1 inconclusive); 3 calibrated quantities shown"
  std::string summary_line() const;

  // [{name, kind, description, value, ci95, n, expected, tolerance, comparison, margin, passed,
  //   skipped, skip_reason, inconclusive, target, paper, negative_control, details}]
  nlohmann::json to_json() const;

 private:
  std::vector<std::string> skip_;
  std::vector<Check> checks_;
};

}  // namespace rootdem::workflow
