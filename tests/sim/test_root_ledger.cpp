// The growth model's energy ledger: without dissipation, the world's mechanical energy changes by
// exactly what the ledger books (new springs, stiffening, thickening of bonds and joints, the
// gravity and kinetic energy of added mass, completion); with dissipation, by no more.
#include <cmath>
#include <gtest/gtest.h>

#include "sim/root_model.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/sim_scenes.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

TEST(RootLedger, BooksEveryEnergyChangeOfAnUndampedRootInVacuum) {
  SceneDef s = test::empty_scene();
  s.box.width_m = 0.05;
  s.box.height_m = s.box.generation_height_m = 0.3;
  s.root.enabled = true;
  s.root.n0_x_m = 0.025;
  s.root.n0_y_m = 0.28;
  s.numerics.gravity_m_s2 = 9.81;                  // the added mass's gravity energy counts
  s.contacts.root_root = {3000, 180, 0, 0, 0};     // no dashpots: nothing dissipates
  s.root.virtual_spring_kn_N_m = 500;
  s.root.bending_stiffness_N_m2 = 1e-8;
  s.numerics.dt_s = 1e-6;
  World world(s);
  RootModel root(s);
  world.set_hook(&root);
  root.create_initial_chain(world);
  root.start_growth(world);
  const double e0 = world.energy().total();
  for (int k = 0; k < 20000; ++k) world.step();  // 0.02 s
  const RootEnergyLedger& l = root.ledger();
  const double change = world.energy().total() - e0;
  ASSERT_GT(root.chain().size(), 30u);
  ASSERT_GT(l.gross_supplied_J, 1e-3);
  EXPECT_NEAR(change, l.net_J(), 0.01 * l.gross_supplied_J) << "the energy the world gained is what the ledger booked";
  // Every entry this run exercises matters: leaving any one out misses by more than the tolerance.
  for (const auto& [name, value] : {std::pair{"precompression", l.precompression_J}, {"thickening", l.thickening_J},
                                    {"added mass potential", l.added_mass_potential_J},
                                    {"accretion kinetic", l.accretion_kinetic_J}, {"completion", l.completion_J}})
    EXPECT_GT(std::fabs(value), 0.02 * l.gross_supplied_J) << name << " is not negligible in this run";
  EXPECT_LT(l.accretion_kinetic_J, 0) << "mass accreted at rest costs kinetic energy";
}

TEST(RootLedger, ADampedRootInSoilNeverGainsMoreThanTheLedgerSupplies) {
  const SceneDef scene = test::short_growth_scene();
  Simulation sim(scene);
  SimulationObserver quiet;
  sim.prepare_bed({}, quiet);
  sim.grow(quiet);  // the guard checks every 200 steps; it would throw past its tolerance
  EXPECT_GT(sim.root().ledger().gross_supplied_J, 0.0);
  EXPECT_LT(sim.guard().worst_excess_fraction(), 0.5 * scene.numerics.guard_energy_tolerance)
      << "energy above the budget, as a fraction of the growth work";
}

}  // namespace rootdem
