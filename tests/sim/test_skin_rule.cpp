// The Verlet skin is sized from the soil's speeds, except that an element that travelled less than a
// quarter of what its speed would carry it over the list's age counts with the speed of its travel:
// a disk that rattles fast in its cage goes nowhere and must not widen every element's list (in the
// settled paper bed it held the skin at its 0.6 mm ceiling; experiments/bench/2026-12-18_skin.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "tests/support/small_worlds.hpp"

namespace rootdem {
namespace {

constexpr double kDt_s = 2.5e-5;

// Two soil disks far apart in a box without gravity: one rattles, reversing its 1.2 m/s every step
// (or, for the control, travels at that speed), the other drifts at 0.05 m/s and so keeps the list
// rebuilding. Returns the skin after `steps`.
double skin_after(int steps, bool rattler_travels, std::uint64_t* rebuilds = nullptr) {
  World w(test::empty_scene());
  const std::uint32_t fast = w.add_soil(0.012, 0.025, 0, 1);
  const std::uint32_t slow = w.add_soil(0.035, 0.025, 0, 1);
  w.set_gravity(0, 0);
  w.set_dt(kDt_s);
  auto& s = w.particles().state;
  s.vx[slow] = 0.05;
  for (int k = 0; k < steps; ++k) {
    s.vx[fast] = rattler_travels || k % 2 == 0 ? 1.2 : -1.2;
    w.step();
  }
  if (rebuilds) *rebuilds = w.rebuilds();
  return w.skin_m();
}

TEST(SkinRule, ARattlingDiskLeavesTheSkinAtItsFloor) {
  const NumericsDef num = test::empty_scene().numerics;
  std::uint64_t rebuilds = 0;
  // 0.05 m/s over ten steps, twice: 25 µm, under the floor.
  EXPECT_DOUBLE_EQ(skin_after(2000, false, &rebuilds), num.skin_m);
  // The drifting disk crosses half the 0.2 mm floor every 80 steps.
  EXPECT_GE(rebuilds, 20u);
  // What the rattler's speed alone would ask: 2 × 1.2 m/s × 2.5e-5 s × 10 steps = 0.6 mm.
  EXPECT_GE(2.0 * 1.2 * kDt_s * num.rebuild_target_steps, num.max_skin_m);
}

// Negative control: the same speed, travelled, takes the skin to its ceiling.
TEST(SkinRule, ADiskThatTravelsAsFastWidensTheSkin) {
  EXPECT_DOUBLE_EQ(skin_after(200, true), test::empty_scene().numerics.max_skin_m);
}

// On straight-line motion the travelled distance is the speed's: the skin is 2 v dt N.
TEST(SkinRule, UniformMotionGivesTheSpeedsSkin) {
  World w(test::empty_scene());
  w.add_soil(0.010, 0.020, 0, 1);
  w.add_soil(0.010, 0.030, 0, 1);
  w.set_gravity(0, 0);
  w.set_dt(kDt_s);
  auto& s = w.particles().state;
  for (std::size_t i = 0; i < 2; ++i) s.vx[i] = 0.5;
  for (int k = 0; k < 400; ++k) w.step();
  ASSERT_GE(w.rebuilds(), 2u);
  EXPECT_NEAR(w.skin_m(), 2.0 * 0.5 * kDt_s * test::empty_scene().numerics.rebuild_target_steps, 1e-12);
}

// Free fall from rest travels half of speed × age: it counts with its speed, so a falling bed's skin
// is what it was before the rule (the bit-for-bit claim for beds rests on this). The rejected rule,
// travel over age, would give half. Gravity is 100 g so the skin leaves its floor within the box.
TEST(SkinRule, FreeFallCountsWithItsSpeed) {
  World w(test::empty_scene());
  w.add_soil(0.010, 0.045, 0, 1);
  w.add_soil(0.030, 0.045, 0, 1);
  w.set_gravity(0, -981.0);
  w.set_dt(kDt_s);
  const NumericsDef num = test::empty_scene().numerics;
  int checked = 0;
  for (int k = 0; k < 400 && checked < 3; ++k) {
    const double vy = w.particles().state.vy[0];  // the rebuild happens before this step's push
    const std::uint64_t before = w.rebuilds();
    w.step();
    if (w.rebuilds() == before) continue;
    const double wanted = 2.0 * std::sqrt(vy * vy) * (kDt_s * 1.0) * double(num.rebuild_target_steps);
    if (wanted <= num.skin_m || wanted >= num.max_skin_m) continue;  // clamped: says nothing
    EXPECT_DOUBLE_EQ(w.skin_m(), wanted) << "rebuild " << w.rebuilds();  // not the half of travel over age
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

// Soil added after a build has no build position: it counts with its speed (and the rule reads no
// build position it does not have; the sanitizer build would see that).
TEST(SkinRule, SoilAddedAfterABuildCountsWithItsSpeed) {
  World w(test::empty_scene());
  w.add_soil(0.010, 0.020, 0, 1);
  w.set_gravity(0, 0);
  w.set_dt(kDt_s);
  for (int k = 0; k < 20; ++k) w.step();
  const std::uint64_t before = w.rebuilds();
  const std::uint32_t added = w.add_soil(0.030, 0.030, 0, 1);
  w.particles().state.vx[added] = 1.2;
  w.step();
  EXPECT_EQ(w.rebuilds(), before + 1);
  EXPECT_DOUBLE_EQ(w.skin_m(), test::empty_scene().numerics.max_skin_m);
}

}  // namespace
}  // namespace rootdem
