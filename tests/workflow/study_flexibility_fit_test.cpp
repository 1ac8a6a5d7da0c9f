// The flexibility study's fits on data whose law is known.
#include <cmath>
#include <gtest/gtest.h>

#include "workflow/flexibility_fit.hpp"

namespace rootdem::workflow {

TEST(FlexibilityFit, RecoversAnExponentialWithACiThatHoldsIt) {
  // F = 0.10 + 0.07·exp(−η / 30) N over four decades of η, ±1 % scatter alternating in sign, SEs 1 %.
  std::vector<double> eta, f, se;
  int k = 0;
  for (double e : {0.5, 2.0, 6.0, 17.0, 50.0, 170.0, 1700.0, 17000.0}) {
    const double exact = 0.10 + 0.07 * std::exp(-e / 30.0);
    eta.push_back(e);
    f.push_back(exact * (1 + ((k++ % 2) ? 0.01 : -0.01)));
    se.push_back(0.01 * exact);
  }
  const ExponentialFit fit = fit_exponential(eta, f, se);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.eta_c, 30.0, 6.0);
  EXPECT_LT(fit.eta_c_low, 30.0);
  EXPECT_GT(fit.eta_c_high, 30.0);
  EXPECT_LT(fit.f_stiff_low, 0.17);
  EXPECT_GT(fit.f_stiff_high, 0.17);
  EXPECT_NEAR(fit.f_flexible, 0.10, 0.003);
  EXPECT_GT(fit.r_squared, 0.98);
}

TEST(FlexibilityFit, AFlatForceLeavesTheDecayLengthUnbounded) {
  // No trend: any η_c explains the data as well, so its CI spans the whole grid.
  const std::vector<double> eta{1, 10, 100, 1000, 10000}, f{0.30, 0.31, 0.29, 0.30, 0.305},
      se{0.01, 0.01, 0.01, 0.01, 0.01};
  const ExponentialFit fit = fit_exponential(eta, f, se);
  ASSERT_TRUE(fit.ok);
  EXPECT_TRUE(std::isinf(fit.eta_c_high) || fit.eta_c_low == 0.0);
}

TEST(FlexibilityFit, PowerLawExponentOfABucklingLimitedForce) {
  // P ∝ √EI ∝ η^(−1/2): the power-law fit finds −½ and the exponential fits it worse.
  std::vector<double> eta, f, se;
  for (double e : {1.0, 10.0, 100.0, 1000.0, 10000.0}) {
    eta.push_back(e);
    f.push_back(0.5 / std::sqrt(e));
    se.push_back(0.02 * f.back());
  }
  const PowerLawFit p = fit_power_law(eta, f, se);
  ASSERT_TRUE(p.ok);
  EXPECT_NEAR(p.exponent, -0.5, 1e-9);
  EXPECT_NEAR(p.r_squared, 1.0, 1e-9);
  EXPECT_LE(fit_exponential(eta, f, se).r_squared, p.r_squared + 1e-9);
}

TEST(FlexibilityFit, TooFewPointsIsNoFit) {
  EXPECT_FALSE(fit_exponential({1, 2, 3}, {0.3, 0.2, 0.1}, {0.01, 0.01, 0.01}).ok);
  EXPECT_DOUBLE_EQ(dimensionless_flexibility(1000, 1.2e-3, 1.728e-6), 1.0);
}

}  // namespace rootdem::workflow
