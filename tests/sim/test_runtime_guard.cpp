// The runtime guard stops a blow-up with the step and the element, and leaves a stable run alone.
#include <cmath>
#include <functional>
#include <limits>
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "sim/root_model.hpp"
#include "sim/runtime_guard.hpp"
#include "sim/soil_generation.hpp"
#include "tests/sim/sim_scenes.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

SceneDef small_bed(double dt) {
  SceneDef s = test::dropped_bed(200, DampingRule::PairCritical);
  s.numerics.dt_s = dt;
  s.numerics.guard_every_steps = 20;
  return s;
}

// Steps until the guard throws; returns its message ("" if it never did).
std::string run_guarded(const SceneDef& scene, int steps) {
  World world(scene);
  place_soil(world, scene, {});
  RuntimeGuard guard(scene.numerics);
  guard.begin_phase(world, "test");
  try {
    for (int k = 0; k < steps; ++k) {
      world.step();
      guard.check(world);
    }
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

// The message check_now throws once `corrupt` has changed the world after the phase began ("" if
// it passes).
std::string message_after(World& world, const NumericsDef& numerics, const std::function<void(World&)>& corrupt) {
  RuntimeGuard guard(numerics);
  guard.begin_phase(world, "test");
  corrupt(world);
  try {
    guard.check_now(world);
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RuntimeGuard, StableRunPasses) { EXPECT_EQ(run_guarded(small_bed(2.5e-5), 6000), ""); }

TEST(RuntimeGuard, BlowUpIsStoppedWithStepAndElement) {
  const std::string msg = run_guarded(small_bed(1.2e-4), 20000);
  ASSERT_NE(msg, "") << "a step past the critical one must be caught";
  EXPECT_NE(msg.find("step "), std::string::npos) << msg;
  EXPECT_NE(msg.find("element "), std::string::npos) << msg;
  EXPECT_NE(msg.find("reduce dt_s"), std::string::npos) << msg;
}

TEST(RuntimeGuard, NonFiniteStateIsReported) {
  const SceneDef scene = small_bed(2.5e-5);
  World world(scene);
  place_soil(world, scene, {});
  const std::string msg = message_after(world, scene.numerics, [](World& w) {
    w.particles().state.vx[7] = std::numeric_limits<double>::quiet_NaN();
  });
  ASSERT_NE(msg, "") << "NaN not detected";
  EXPECT_NE(msg.find("element 7"), std::string::npos) << msg;
  EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
}

TEST(RuntimeGuard, EnergyRiseWithoutInputIsReported) {
  const SceneDef scene = small_bed(2.5e-5);
  World world(scene);
  place_soil(world, scene, {});
  RuntimeGuard guard(scene.numerics);
  for (int k = 0; k < 2000; ++k) world.step();
  guard.begin_phase(world, "test");
  for (std::size_t i = 0; i < world.particles().size(); ++i) world.particles().state.vy[i] += 1.0;  // energy from nowhere
  try {
    guard.check_now(world);
    FAIL() << "energy rise not detected";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("energy"), std::string::npos) << e.what();
  }
}

namespace {

// A root held in place with one soil disk of radius 1 mm at distance `gap_m` beyond touching the
// root element `k` (negative: overlapping).
struct RootAndGrain {
  explicit RootAndGrain(double overlap_m) : scene(make()), world(scene), root(scene), guard(scene.numerics) {
    const auto disks = RootModel::initial_disks(scene);
    const auto& d = disks[5];
    world.add_soil(d.x_m + d.r_m + 1e-3 - overlap_m, d.y_m, 0, 0);
    world.set_hook(&root);
    root.create_initial_chain(world);
    world.rebuild_now();
    world.step();
    guard.watch_root(&root);
    guard.begin_phase(world, "test");
  }
  static SceneDef make() {
    SceneDef s = test::empty_scene();
    s.root.enabled = true;
    s.root.n0_x_m = 0.025;
    s.root.n0_y_m = 0.04;
    s.soil.radii_m = {1e-3};
    return s;
  }
  SceneDef scene;
  World world;
  RootModel root;
  RuntimeGuard guard;
};

}  // namespace

TEST(RuntimeGuard, RootSoilOverlapIsReported) {
  RootAndGrain deep(1.6 * 0.75e-3);  // 1.6 radii of the 1.5 mm element: past the 1.5 limit
  try {
    deep.guard.check_now(deep.world);
    FAIL() << "root–soil overlap not detected";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("overlap of root"), std::string::npos) << e.what();
  }
  RootAndGrain touching(0.2 * 0.75e-3);  // an ordinary contact
  EXPECT_NO_THROW(touching.guard.check_now(touching.world));
}

TEST(RuntimeGuard, GrowthToleranceIsAFractionOfTheGrowthWorkNotOfTheBedsEnergy) {
  // A bed holding far more energy than growth supplies (here a 1 kg disk 40 mm up: 0.39 J), growth
  // work 1 mJ booked. An unbooked 0.1 mJ (10 % of the growth work) trips the guard; 0.01 mJ does
  // not. Against 5 % of the bed's 0.39 J, neither would.
  auto run = [](double injected_J, double growth_J) -> std::string {
    SceneDef scene = test::empty_scene();
    scene.soil.radii_m = {1e-3};
    scene.soil.layers[0].density_kg_m3 = 1.0 / (M_PI * 1e-6 * scene.box.thickness_m);  // a 1 kg disk
    scene.numerics.gravity_m_s2 = 9.81;
    World world(scene);
    world.add_soil(0.025, 0.04, 0, 0);
    RuntimeGuard guard(scene.numerics);
    guard.begin_phase(world, "growth", 1e-4);
    EXPECT_GT(world.energy().total(), 0.3);
    guard.add_supplied_energy(growth_J, growth_J);
    // The booked growth work arrives as kinetic energy, with the unbooked part on top.
    world.particles().state.vy[0] = std::sqrt(2 * (growth_J + injected_J) / world.particles().props.mass_kg[0]);
    try {
      guard.check_now(world);
    } catch (const SimulationError& e) {
      return e.what();
    }
    return "";
  };
  const std::string msg = run(1e-4, 1e-3);
  EXPECT_NE(msg, "") << "10 % of the growth work from no booked source";
  EXPECT_NE(msg.find("growth work"), std::string::npos) << msg;
  EXPECT_EQ(run(1e-5, 1e-3), "") << "1 % stays within the 5 % tolerance";
  // Before any growth work the floor (0.1 mJ here) is the basis: 10 % of it trips, 1 % does not.
  EXPECT_NE(run(1e-5, 0.0), "");
  EXPECT_EQ(run(1e-6, 0.0), "");
}

}  // namespace rootdem

namespace rootdem {

namespace {

// Two identical overlapping pairs (A: elements 0-1, B: 2-3, B above A) and, at `threads`, the
// overlap the world reports as the worst.
World::WorstOverlap worst_of_two_equal_pairs(int threads) {
  SceneDef s = test::empty_scene();
  s.numerics.parallel_min_elements = 0;  // share even four elements between the threads
  s.numerics.threads = static_cast<std::uint32_t>(threads);
  World world(s);
  const double r = s.soil.radii_m[0];
  for (double y : {0.01, 0.03}) {
    world.add_soil(0.020, y, 0, 0);
    world.add_soil(0.020 + 1.5 * r, y, 0, 0);  // dy = 0 in both: the two overlaps are equal to the bit
  }
  world.rebuild_now();
  return world.worst_overlap();
}

}  // namespace

// The parallel search keeps the serial answer: the first of equal overlaps, whatever the threads.
TEST(RuntimeGuard, WorstOverlapIsTheFirstOfEqualOnesWhateverTheThreads) {
  for (int threads : {1, 2}) {
    const World::WorstOverlap w = worst_of_two_equal_pairs(threads);
    EXPECT_NEAR(w.fraction, 0.5, 1e-12) << threads;
    EXPECT_EQ(w.i, 0u) << threads;
    EXPECT_EQ(w.j, 1u) << threads;
  }
}

// Three bad elements (one outside the box, two non-finite): the guard names the first in index
// order, with its own message, on one thread and on two.
TEST(RuntimeGuard, NamesTheFirstBadElementWhateverTheThreads) {
  for (int threads : {1, 2}) {
    SceneDef scene = small_bed(2.5e-5);
    scene.numerics.parallel_min_elements = 0;
    scene.numerics.threads = static_cast<std::uint32_t>(threads);
    World world(scene);
    place_soil(world, scene, {});
    const std::string msg = message_after(world, scene.numerics, [](World& w) {
      w.particles().state.w[150] = std::numeric_limits<double>::infinity();
      w.particles().state.vx[40] = std::numeric_limits<double>::quiet_NaN();
      w.particles().state.x[20] = -1.0;
    });
    ASSERT_NE(msg, "") << "bad elements not detected";
    EXPECT_NE(msg.find("element 20 "), std::string::npos) << msg;
    EXPECT_NE(msg.find("left the box"), std::string::npos) << msg;
  }
}

}  // namespace rootdem
