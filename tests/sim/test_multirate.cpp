// Multi-rate growth (numerics.growth_soil_step_multiple = n): the soil steps once every n root steps,
// by n·dt, under the mean of the root's push over them. What must hold:
//  – momentum is exact: over each soil step the soil takes the impulse the root gives, no more
//    (control: a hook that leaves out the 1/n weight gives the soil n times it);
//  – a run killed at a checkpoint and resumed is the uninterrupted run bit for bit, with a
//    checkpoint time that falls inside a soil step;
//  – over the first millisecond of growth (200 root steps, before the chaos of the granular bed
//    parts any two runs: a 0.2 % change of the step moves the tip 0.003 mm by then, 3 mm by 20 ms)
//    the root follows the single-rate run's root, and the same growth with the root passing
//    through the soil untouched does not (the control);
//  – scenes that cannot use it are refused with the key named.
#include <cmath>
#include <gtest/gtest.h>
#include <string>

#include "common/error.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/bed_folder.hpp"
#include "tests/sim/sim_scenes.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

// A spring between one root element and one soil element, in tension or compression, that puts
// its force on the soil with the world's soil weight (or, for the control, without it).
class SpringHook final : public StepHook {
 public:
  SpringHook(std::uint32_t root, std::uint32_t soil, bool weighted) : root_(root), soil_(soil), weighted_(weighted) {}
  void add_forces(World& w) override {
    auto& s = w.particles().state;
    const double dx = s.x[soil_] - s.x[root_], dy = s.y[soil_] - s.y[root_];
    const double d = std::hypot(dx, dy);
    const double f = kStiffness_N_m * (d - kRest_m);  // > 0 pulls the two together
    const double fx = f * dx / d, fy = f * dy / d;
    const double weight = weighted_ ? w.soil_force_weight() : 1.0;
    s.fx[root_] += fx;
    s.fy[root_] += fy;
    s.fx[soil_] -= weight * fx;
    s.fy[soil_] -= weight * fy;
  }
  void after_step(World&) override {}
  void on_soil_permuted(const std::vector<std::uint32_t>&) override {}
  void on_soil_rebuilt(World&) override {}
  double stored_energy_J(const World&) const override { return 0; }

  static constexpr double kStiffness_N_m = 50.0;
  static constexpr double kRest_m = 4e-3;

 private:
  std::uint32_t root_, soil_;
  bool weighted_;
};

struct Momentum {
  double x = 0, y = 0;
};

Momentum momentum(const World& w) {
  const auto& s = w.particles().state;
  const auto& p = w.particles().props;
  Momentum m;
  for (std::size_t i = 0; i < w.particles().size(); ++i) {
    m.x += p.mass_kg[i] * s.vx[i];
    m.y += p.mass_kg[i] * s.vy[i];
  }
  return m;
}

// Largest |momentum| over the soil steps of 200 root steps of the spring pair, relative to the
// largest impulse the spring gives in one soil step.
double momentum_error(bool weighted) {
  World w(test::empty_scene());
  const std::uint32_t soil = w.add_soil(0.025, 0.025, 0, 2);
  const std::uint32_t root = w.add_root(0.030, 0.027, 0.5e-3, 0, false);  // stretched: d ≈ 5.4 mm
  SpringHook hook(root, soil, weighted);
  w.set_hook(&hook);
  w.set_gravity(0, 0);
  w.set_dt(2e-6);
  w.set_soil_step_multiple(5);
  const double impulse = SpringHook::kStiffness_N_m * 1.4e-3 * 5 * 2e-6;
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    w.step();
    if (!w.at_soil_step_boundary()) continue;
    const Momentum m = momentum(w);
    worst = std::max(worst, std::hypot(m.x, m.y) / impulse);
  }
  return worst;
}

// short_growth_scene() at a 5e-6 s growth step (its dt_s is 2.5e-5 s: up to 5 root steps per soil
// step) with the soil stepping once every `multiple` root steps.
SceneDef growth_scene(std::uint32_t multiple, bool root_soil_contacts = true) {
  SceneDef s = test::short_growth_scene();
  s.numerics.growth_dt_s = 5e-6;
  s.numerics.growth_soil_step_multiple = multiple;
  s.controls.root_soil_contacts = root_soil_contacts;
  return s;
}

struct Grown {
  double tip_x_mm, tip_depth_mm;
  std::size_t elements;
};

Grown grow(test::BedFolder& beds, const SceneDef& scene) {
  const auto sim = beds.prepared(scene);
  SimulationObserver quiet;
  sim->grow(quiet);
  const auto& row = sim->timeseries().back();
  return {row.tip_x_mm, row.tip_depth_mm, sim->root().chain().size()};
}

double tip_distance_mm(const Grown& a, const Grown& b) {
  return std::hypot(a.tip_x_mm - b.tip_x_mm, a.tip_depth_mm - b.tip_depth_mm);
}

}  // namespace

TEST(MultiRate, SoilTakesTheImpulseTheRootGives) {
  // Round-off only: the impulses are equal and opposite by construction.
  EXPECT_LT(momentum_error(true), 1e-9);
  // Control: without the weight the soil takes n = 5 times the root's impulse, so momentum grows
  // by 4 impulses per soil step.
  EXPECT_GT(momentum_error(false), 1.0);
}

TEST(MultiRate, ResumedRunIsTheUninterruptedRun) {
  test::BedFolder beds("multirate-resume");
  // Checkpoints every 2,004 root steps: the first falls inside a soil step and waits for its end.
  SceneDef scene = growth_scene(5);
  scene.output.checkpoint_every_s = 0.01002;
  SimulationObserver quiet;
  const auto whole = beds.prepared(scene);
  whole->grow(quiet);

  struct Kill : SimulationObserver {
    Simulation* sim = nullptr;
    std::filesystem::path path;
    void on_checkpoint() override {
      ASSERT_TRUE(sim->world().at_soil_step_boundary());
      sim->save_checkpoint(path);
      throw std::runtime_error("killed");
    }
  } kill;
  const auto killed = beds.prepared(scene);
  kill.sim = killed.get();
  kill.path = beds.path() / "ck.rdck";
  EXPECT_THROW(killed->grow(kill), std::runtime_error);

  Simulation resumed(scene);
  resumed.load_checkpoint(kill.path);
  EXPECT_GT(resumed.growth_time_s(), 0.01002);  // the next soil-step boundary, not the requested time
  resumed.grow(quiet);
  EXPECT_EQ(test::state_hash(resumed.world()), test::state_hash(whole->world()));
  ASSERT_EQ(resumed.timeseries().size(), whole->timeseries().size());
  for (std::size_t k = 0; k < whole->timeseries().size(); ++k)
    EXPECT_EQ(resumed.timeseries()[k].tip_depth_mm, whole->timeseries()[k].tip_depth_mm) << k;
}

TEST(MultiRate, RootFollowsTheSingleRateRootOverAMillisecond) {
  test::BedFolder beds("multirate-follow");
  auto first_millisecond = [](SceneDef s) {
    s.growth.duration_s = 1e-3;
    s.output.times_s = {0.0, 1e-3};
    return s;
  };
  const Grown single = grow(beds, first_millisecond(growth_scene(1)));
  const Grown multi = grow(beds, first_millisecond(growth_scene(5)));
  const Grown untouched = grow(beds, first_millisecond(growth_scene(5, false)));
  // 2 % of the cap element's diameter (1 mm); the tip advances about 1 mm in the millisecond.
  // Measured when the test was written: 0.0025 mm (multi-rate), 1.03 mm (untouched).
  constexpr double kTipTolerance_mm = 0.02;
  EXPECT_LT(tip_distance_mm(multi, single), kTipTolerance_mm)
      << "single-rate tip (" << single.tip_x_mm << ", " << single.tip_depth_mm << ") mm, multi-rate (" << multi.tip_x_mm
      << ", " << multi.tip_depth_mm << ") mm";
  EXPECT_LE(std::abs(double(multi.elements) - double(single.elements)), 1.0);
  // Control: the same growth with no soil to push against is told apart.
  EXPECT_GT(tip_distance_mm(untouched, single), kTipTolerance_mm)
      << "untouched tip (" << untouched.tip_x_mm << ", " << untouched.tip_depth_mm << ") mm";
}

TEST(MultiRate, ScenesThatCannotUseItAreRefused) {
  auto refused = [](std::initializer_list<const char*> set, const std::string& words) {
    try {
      test::tiny_scene(set);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  // The tiny scene's dt_s (2.5e-5 s) holds at most 2 of its growth steps (1e-5 s).
  EXPECT_EQ(test::tiny_scene({"numerics.growth_soil_step_multiple=2"}).numerics.growth_soil_step_multiple, 2u);
  refused({"numerics.growth_soil_step_multiple=3"}, "growth_soil_step_multiple");
  refused({"numerics.growth_soil_step_multiple=0"}, "growth_soil_step_multiple");
  refused({"numerics.growth_soil_step_multiple=2", "numerics.integrator=\"verlet_predicted\""}, "leapfrog");
  refused({"numerics.growth_soil_step_multiple=2", "sleeping.enabled=true"}, "sleeping");
}

}  // namespace rootdem
