#include "workflow/flexibility_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>

#include "workflow/not_a_number.hpp"

namespace rootdem::workflow {

namespace {

// y = c0 + c1·x by weighted least squares (GSL), with the weighted R² of the fit.
struct WeightedLine {
  double c0 = 0, c1 = 0, cov00 = 0, cov11 = 0, chisq = 0, r_squared = kNaN;
};

WeightedLine weighted_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& w) {
  WeightedLine l;
  double cov01;
  gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &l.c0, &l.c1, &l.cov00, &cov01, &l.cov11, &l.chisq);
  double wm = 0, ws = 0;
  for (std::size_t k = 0; k < x.size(); ++k) wm += w[k] * y[k], ws += w[k];
  wm /= ws;
  double total = 0;
  for (std::size_t k = 0; k < x.size(); ++k) total += w[k] * (y[k] - wm) * (y[k] - wm);
  if (total > 0) l.r_squared = 1 - l.chisq / total;
  return l;
}

// ln F against x(η), weighted by 1 / var(ln F) ≈ (F / SE)², over the usable points.
struct LogPoints {
  std::vector<double> x, y, w;
};

template <class Abscissa>
LogPoints log_points(const std::vector<double>& eta, const std::vector<double>& f, const std::vector<double>& se,
                     Abscissa abscissa) {
  LogPoints p;
  for (std::size_t k = 0; k < eta.size(); ++k)
    if (f[k] > 0 && se[k] > 0 && std::isfinite(eta[k]) && eta[k] > 0) {
      p.x.push_back(abscissa(eta[k]));
      p.y.push_back(std::log(f[k]));
      p.w.push_back(std::pow(f[k] / se[k], 2));
    }
  return p;
}

}  // namespace

double dimensionless_flexibility(double kn, double d, double ei) { return kn * d * d * d / ei; }

namespace {

// For a given η_c, F = a + b·exp(−η/η_c) is linear in (a, b): weighted normal equations.
struct TwoTerm {
  double a = 0, b = 0, chisq = 0;
  double caa = 0, cab = 0, cbb = 0;  // (XᵀWX)⁻¹
};

TwoTerm solve_two_term(const std::vector<double>& eta, const std::vector<double>& f, const std::vector<double>& w,
                       double eta_c) {
  double s00 = 0, s01 = 0, s11 = 0, r0 = 0, r1 = 0;
  for (std::size_t k = 0; k < eta.size(); ++k) {
    const double g = std::exp(-eta[k] / eta_c);
    s00 += w[k];
    s01 += w[k] * g;
    s11 += w[k] * g * g;
    r0 += w[k] * f[k];
    r1 += w[k] * g * f[k];
  }
  TwoTerm t;
  const double det = s00 * s11 - s01 * s01;
  if (!(det > 0)) {
    t.chisq = std::numeric_limits<double>::infinity();
    return t;
  }
  t.caa = s11 / det;
  t.cab = -s01 / det;
  t.cbb = s00 / det;
  t.a = t.caa * r0 + t.cab * r1;
  t.b = t.cab * r0 + t.cbb * r1;
  for (std::size_t k = 0; k < eta.size(); ++k) {
    const double r = f[k] - t.a - t.b * std::exp(-eta[k] / eta_c);
    t.chisq += w[k] * r * r;
  }
  return t;
}

}  // namespace

ExponentialFit fit_exponential(const std::vector<double>& eta, const std::vector<double>& force,
                               const std::vector<double>& force_se) {
  std::vector<double> x, f, w;
  for (std::size_t k = 0; k < eta.size(); ++k)
    if (force_se[k] > 0 && std::isfinite(eta[k]) && eta[k] > 0 && std::isfinite(force[k])) {
      x.push_back(eta[k]);
      f.push_back(force[k]);
      w.push_back(1 / (force_se[k] * force_se[k]));
    }
  ExponentialFit fit;
  const std::size_t n = x.size();
  if (n < 4) return fit;
  const double lo = std::log(*std::min_element(x.begin(), x.end()) / 10);
  const double hi = std::log(*std::max_element(x.begin(), x.end()) * 10);
  constexpr int kGrid = 600;
  std::vector<double> grid(kGrid), chisq(kGrid);
  int best = 0;
  for (int g = 0; g < kGrid; ++g) {
    grid[g] = std::exp(lo + (hi - lo) * g / (kGrid - 1));
    chisq[g] = solve_two_term(x, f, w, grid[g]).chisq;
    if (chisq[g] < chisq[best]) best = g;
  }
  const TwoTerm t = solve_two_term(x, f, w, grid[best]);
  const double s2 = std::max(1.0, t.chisq / double(n - 3));
  const double tq = gsl_cdf_tdist_Pinv(0.975, double(n - 3));
  const double limit = t.chisq + tq * tq * s2;
  int g0 = best, g1 = best;
  while (g0 > 0 && chisq[g0 - 1] <= limit) --g0;
  while (g1 + 1 < kGrid && chisq[g1 + 1] <= limit) ++g1;
  const double inf = std::numeric_limits<double>::infinity();
  fit.ok = true;
  fit.eta_c = grid[best];
  fit.eta_c_low = g0 == 0 ? 0.0 : grid[g0];
  fit.eta_c_high = g1 == kGrid - 1 ? inf : grid[g1];
  fit.f_flexible = t.a;
  const double ha = tq * std::sqrt(t.caa * s2);
  fit.f_flexible_low = t.a - ha;
  fit.f_flexible_high = t.a + ha;
  fit.f_stiff = t.a + t.b;  // η → 0
  const double hs = tq * std::sqrt((t.caa + 2 * t.cab + t.cbb) * s2);
  fit.f_stiff_low = fit.f_stiff - hs;
  fit.f_stiff_high = fit.f_stiff + hs;
  double wm = 0, ws = 0;
  for (std::size_t k = 0; k < n; ++k) wm += w[k] * f[k], ws += w[k];
  wm /= ws;
  double total = 0;
  for (std::size_t k = 0; k < n; ++k) total += w[k] * (f[k] - wm) * (f[k] - wm);
  fit.r_squared = total > 0 ? 1 - t.chisq / total : kNaN;
  return fit;
}

PowerLawFit fit_power_law(const std::vector<double>& eta, const std::vector<double>& force,
                          const std::vector<double>& force_se) {
  const LogPoints p = log_points(eta, force, force_se, [](double e) { return std::log(e); });
  PowerLawFit out;
  if (p.x.size() < 3) return out;
  const WeightedLine l = weighted_line(p.x, p.y, p.w);
  out.ok = true;
  out.exponent = l.c1;
  out.r_squared = l.r_squared;
  return out;
}

}  // namespace rootdem::workflow
