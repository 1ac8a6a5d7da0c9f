#pragma once
// The flexibility study's arithmetic (workflow/study_flexibility.hpp): the dimensionless flexibility and
// the exponential and power-law fits of the tip force against it.
#include <vector>

namespace rootdem::workflow {

// Dimensionless flexibility of a root of bending stiffness EI in a bed of grains of mean diameter
// d whose contacts with the root have normal stiffness k_n: η = k_n·d³ / EI, the ratio of a grain
// contact's stiffness to the root's lateral stiffness over one grain diameter (EI / d³).
double dimensionless_flexibility(double contact_kn_N_m, double mean_grain_diameter_m, double ei_N_m2);

// Weighted least-squares fit of F = F_f + (F_s − F_f)·exp(−η / η_c) to points (η, F ± SE of F):
// F_s the stiff limit (the soil's hardness, η → 0), F_f the flexible limit, η_c the flexibility over
// which the force falls. η_c is found on a logarithmic grid (the model is linear in F_f and F_s for
// a given η_c); its 95 % CI is where the profile χ² stays within t²·s² of its minimum (s² the
// reduced χ² when above 1, t of n − 3 degrees of freedom), and F_s, F_f have Student-t CIs at the
// best η_c. A bound of the η_c CI that reaches the grid's end is reported as unbounded (±inf).
struct ExponentialFit {
  bool ok = false;
  double f_stiff = 0, f_stiff_low = 0, f_stiff_high = 0;
  double f_flexible = 0, f_flexible_low = 0, f_flexible_high = 0;
  double eta_c = 0, eta_c_low = 0, eta_c_high = 0;
  double r_squared = 0;  // weighted
};
ExponentialFit fit_exponential(const std::vector<double>& eta, const std::vector<double>& force,
                               const std::vector<double>& force_se);

// Weighted least-squares fit of ln F = c + b·ln η (the alternative a buckling-limited tip force,
// P ∝ √EI, would follow with b = −½).
struct PowerLawFit {
  bool ok = false;
  double exponent = 0, r_squared = 0;
};
PowerLawFit fit_power_law(const std::vector<double>& eta, const std::vector<double>& force,
                          const std::vector<double>& force_se);

}  // namespace rootdem::workflow
