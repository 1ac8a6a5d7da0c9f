// A settled bed is at rest only below the step where caged disks go unstable. The smallest disks
// pressed against a wall, or squeezed between larger ones, feel several stiff, critically damped
// contacts at once; past a step their explicit update amplifies, and the no-tension joints bound
// the growth, so they rattle in a limit cycle instead of blowing up. The single-contact limit that
// `rootdem check` enforces does not see it (experiments/stability/2026-12-17_caged_disks.md).
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

#include "sim/simulation.hpp"
#include "tests/sim/bed_folder.hpp"
#include "tests/sim/sim_scenes.hpp"

namespace rootdem {

namespace {

struct BedMotion {
  double max_speed_m_s = 0;
  double fraction_over_10mm_s = 0;  // of the soil disks
};

BedMotion settled_bed_motion(const char* dt_override) {
  test::BedFolder beds("bedrest");
  // The tiny scene's 1,200 disks of the paper's three sizes and laws, consolidated for the
  // paper's 1.0 s.
  const SceneDef scene = test::tiny_scene({dt_override, "consolidation.duration_s=1.0"});
  const auto sim = beds.prepared(scene);
  const World& w = sim->world();
  const auto& s = w.particles().state;
  BedMotion m;
  std::uint32_t fast = 0;
  for (std::uint32_t i = 0; i < w.soil_count(); ++i) {
    const double v = std::hypot(s.vx[i], s.vy[i]);
    m.max_speed_m_s = std::max(m.max_speed_m_s, v);
    fast += v > 0.010;
  }
  m.fraction_over_10mm_s = double(fast) / double(w.soil_count());
  return m;
}

}  // namespace

TEST(BedAtRest, SettlesBelowTheCagedDiskLimit) {
  // 2.0e-5 s: every disk at rest to within 5 mm/s (measured: 0.1 mm/s at most).
  const BedMotion quiet = settled_bed_motion("numerics.dt_s=2.0e-5");
  EXPECT_LT(quiet.max_speed_m_s, 0.005);
  EXPECT_EQ(quiet.fraction_over_10mm_s, 0.0);
}

TEST(BedAtRest, RattlesPastIt) {
  // The negative control, at the LAMMPS step of the paper bed (which `check` accepts: its single
  // contacts are stable there): a population of disks never comes to rest (measured: 1-2 % faster
  // than 10 mm/s, up to 0.2 m/s). Should this pass at rest one day, the step limit has moved and
  // the check above no longer tells a stable step from an unstable one.
  const BedMotion hot = settled_bed_motion("numerics.dt_s=2.5e-5");
  EXPECT_GT(hot.fraction_over_10mm_s, 0.003);
  EXPECT_GT(hot.max_speed_m_s, 0.05);
}

}  // namespace rootdem
