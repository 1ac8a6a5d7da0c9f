// The critical step: Eigen's spectral radius against the closed form, and the paper's dt refused.
#include <cmath>
#include <gtest/gtest.h>

#include "sim/scene_toml.hpp"
#include "sim/species.hpp"
#include "sim/stability.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

TEST(Stability, LeapfrogMatchesClosedForm) {
  // Central difference on m ẍ + c ẋ + k x = 0 with the dashpot on v_{n−½}: ωΔt < 2(√(1+ζ²) − ζ).
  for (double zeta : {0.0, 0.3, 1.0, 2.0, 5.0}) {
    const double omega = 1e4;
    const double expected = 2 * (std::sqrt(1 + zeta * zeta) - zeta) / omega;
    EXPECT_NEAR(critical_dt_oscillator(Integrator::Leapfrog, omega, zeta), expected, 1e-6 * expected) << zeta;
  }
}

TEST(Stability, AmplificationCrossesOneAtTheLimit) {
  for (auto integ : {Integrator::Leapfrog, Integrator::VerletPredicted}) {
    const double dt = critical_dt_oscillator(integ, 2e4, 0.7);
    EXPECT_LE(amplification(integ, 2e4, 0.7, 0.99 * dt), 1.0 + 1e-9);
    EXPECT_GT(amplification(integ, 2e4, 0.7, 1.01 * dt), 1.0);
  }
}

TEST(Stability, PapersStepIsPastTheLimit) {
  SceneDef s = load_scene(std::filesystem::path(ROOTDEM_SOURCE_DIR) / "experiments/scenes/paper_uniform.toml");
  const StabilityReport shipped = predict_stability(s, build_species_table(s));
  EXPECT_LE(s.numerics.dt_s, shipped.bed_critical_dt_s) << "the shipped bed passes its own check";
  EXPECT_LE(s.numerics.growth_step_s(), shipped.critical_dt_s) << "and so does its growth step";
  EXPECT_GT(s.numerics.dt_s, shipped.critical_dt_s) << "the root chain needs the finer growth step";
  // With the paper's dt = 1e-4 s and any damping rule the step is refused.
  for (auto rule : {DampingRule::Table, DampingRule::LighterMass, DampingRule::PairCritical}) {
    s.contacts.damping = rule;
    EXPECT_LT(predict_stability(s, build_species_table(s)).critical_dt_s, 1e-4);
  }
  // Undamped, the 0.3 mm disk on the 3000 N/m wall alone has 2/ω = 2√(7.262e-6 kg / 3000 N/m) = 9.84e-5 s.
  s.contacts.damping = DampingRule::Table;
  for (auto* c : {&s.contacts.soil_soil, &s.contacts.wall_soil, &s.contacts.root_soil, &s.contacts.root_root})
    c->cn_Ns_m = c->cs_Ns_m = 0;
  s.root.enabled = false;
  const StabilityReport undamped = predict_stability(s, build_species_table(s));
  EXPECT_NEAR(undamped.critical_dt_s, 9.84e-5, 0.01e-5);
  EXPECT_NE(undamped.limiting.where.find("r=0.3 mm – wall"), std::string::npos) << undamped.limiting.where;
}

TEST(Stability, TableDampingIsUnstableAtTheShippedStep) {
  SceneDef s = load_scene(std::filesystem::path(ROOTDEM_SOURCE_DIR) / "experiments/scenes/paper_uniform.toml");
  s.contacts.damping = DampingRule::Table;
  EXPECT_LT(predict_stability(s, build_species_table(s)).critical_dt_s, s.numerics.dt_s);
}

TEST(Species, LighterMassRuleReproducesTable1) {
  // Table 1's dashpots are 2√(m·K) for the 1 mm soil element (or root element).
  SceneDef s = default_scene();
  s.contacts.damping = DampingRule::LighterMass;
  const SpeciesTable t = build_species_table(s);
  const auto soil1 = t.soil_species(0, 0);
  EXPECT_NEAR(t.between(soil1, soil1).cn_Ns_m, 0.568104, 2e-6);
  EXPECT_NEAR(t.between(soil1, soil1).cs_Ns_m, 0.284052, 2e-6);
  EXPECT_NEAR(t.with_wall(soil1).cn_Ns_m, 0.983985, 2e-6);
  EXPECT_NEAR(t.with_wall(soil1).cs_Ns_m, 0.491992, 2e-6);
}

}  // namespace rootdem
