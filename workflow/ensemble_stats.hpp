#pragma once
// Ensemble statistics of the validation report: the mean of independent runs with its 95 %
// confidence interval (Student t, n − 1 degrees of freedom), the same for paired differences (one
// difference per run, so what the runs share — their packing — cancels), and the decision "the
// interval lies above a bound". Straight-line fits with a slope interval are analysis::fit_line.
#include "common/json.hpp"
#include <optional>
#include <vector>

namespace rootdem::workflow {

struct MeanCi {
  std::size_t n = 0;
  double mean = 0;
  double sd = 0;
  std::optional<double> ci95_half;  // none with fewer than two values

  bool has_ci() const { return ci95_half.has_value(); }
  double low() const { return mean - ci95_half.value_or(0.0); }
  double high() const { return mean + ci95_half.value_or(0.0); }
};

MeanCi mean_ci(const std::vector<double>& values);

// Mean of a[k] − b[k] with its interval; a and b must have the same length (std::invalid_argument).
MeanCi paired_difference_ci(const std::vector<double>& a, const std::vector<double>& b);

// Difference of the means of two independent ensembles (mean(a) − mean(b)) with Welch's interval:
// standard error √(s_a²/n_a + s_b²/n_b), Welch–Satterthwaite degrees of freedom. No interval with
// fewer than two values on either side. `n` is n_a + n_b, `sd` the standard error.
MeanCi welch_difference_ci(const std::vector<double>& a, const std::vector<double>& b);

// t(0.975, dof): the two-sided 95 % Student quantile (GSL).
double t975(double dof);

// True when the interval exists and its lower end is strictly above `bound`: "significantly
// greater". A single value, or an interval touching the bound, is not.
bool ci_lies_above(const MeanCi& m, double bound);

// {n, mean, sd, ci95: [low, high] | null, values}; null mean when n == 0.
nlohmann::json to_json(const MeanCi& m, const std::vector<double>& values);

}  // namespace rootdem::workflow
