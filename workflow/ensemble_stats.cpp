#include "workflow/ensemble_stats.hpp"

#include <cmath>
#include <gsl/gsl_cdf.h>
#include <stdexcept>

namespace rootdem::workflow {

double t975(double dof) { return gsl_cdf_tdist_Pinv(0.975, dof); }

MeanCi mean_ci(const std::vector<double>& values) {
  MeanCi m;
  m.n = values.size();
  if (m.n == 0) return m;
  for (double v : values) m.mean += v;
  m.mean /= double(m.n);
  if (m.n < 2) return m;
  double ss = 0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / double(m.n - 1));
  m.ci95_half = t975(double(m.n - 1)) * m.sd / std::sqrt(double(m.n));
  return m;
}

MeanCi paired_difference_ci(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size())
    throw std::invalid_argument("paired_difference_ci: " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                                " values, a pair needs one of each");
  std::vector<double> d(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) d[k] = a[k] - b[k];
  return mean_ci(d);
}

MeanCi welch_difference_ci(const std::vector<double>& a, const std::vector<double>& b) {
  const MeanCi ma = mean_ci(a), mb = mean_ci(b);
  MeanCi d;
  d.n = ma.n + mb.n;
  if (ma.n == 0 || mb.n == 0) return d;
  d.mean = ma.mean - mb.mean;
  if (ma.n < 2 || mb.n < 2) return d;
  const double va = ma.sd * ma.sd / double(ma.n), vb = mb.sd * mb.sd / double(mb.n);
  d.sd = std::sqrt(va + vb);
  if (d.sd == 0) {
    d.ci95_half = 0.0;
    return d;
  }
  const double dof = (va + vb) * (va + vb) / (va * va / double(ma.n - 1) + vb * vb / double(mb.n - 1));
  d.ci95_half = t975(dof) * d.sd;
  return d;
}

bool ci_lies_above(const MeanCi& m, double bound) { return m.has_ci() && std::isfinite(m.low()) && m.low() > bound; }

nlohmann::json to_json(const MeanCi& m, const std::vector<double>& values) {
  nlohmann::json j;
  j["n"] = m.n;
  j["mean"] = m.n ? nlohmann::json(m.mean) : nlohmann::json(nullptr);
  j["sd"] = m.n > 1 ? nlohmann::json(m.sd) : nlohmann::json(nullptr);
  j["ci95"] = m.ci95_half ? nlohmann::json::array({m.low(), m.high()}) : nlohmann::json(nullptr);
  j["values"] = values;
  return j;
}

}  // namespace rootdem::workflow
