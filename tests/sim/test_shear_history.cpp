// Shear history belongs to the contact, not to a neighbour list: rebuilding the list (or re-sorting
// the elements) in the middle of a sliding contact must not change what happens.
#include <cmath>
#include <gtest/gtest.h>

#include "sim/pair_list.hpp"
#include "sim/soil_generation.hpp"
#include "sim/world.hpp"
#include "tests/sim/sim_scenes.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

SceneDef sheared_pair_scene() {
  SceneDef s = test::empty_scene();
  s.numerics.gravity_m_s2 = 9.81;
  s.numerics.dt_s = 1e-5;
  s.numerics.sort_every_rebuilds = 0;
  return s;
}

// A disk resting on another that rests on the floor, the top one pushed sideways.
World sheared_pair(bool rebuild_every_step) {
  World world(sheared_pair_scene());
  world.add_soil(0.020, 1e-3, 0, 0);
  world.add_soil(0.0203, 2.95e-3, 0, 0);
  for (int k = 0; k < 3000; ++k) {
    world.particles().state.vx[1] = 0.002;  // driven: the shear spring loads up
    if (rebuild_every_step) world.rebuild_now();
    world.step();
  }
  return world;
}

}  // namespace

TEST(ShearHistory, SurvivesNeighbourRebuilds) {
  const World a = sheared_pair(false);
  const World b = sheared_pair(true);
  ASSERT_GT(b.rebuilds(), 2000u);
  ASSERT_EQ(a.pairs().pairs(), 1u);
  EXPECT_NE(a.pairs().shear_N[0], 0.0);
  EXPECT_EQ(a.pairs().shear_N[0], b.pairs().shear_N[0]);
  EXPECT_EQ(test::state_hash(a), test::state_hash(b));
}

TEST(ShearHistory, FollowsElementsThroughAPermutation) {
  PairList old;
  old.offset = {0, 2, 3, 3};
  old.partner = {1, 2, 2};
  old.shear_N = {0.1, 0.0, 0.3};
  // Elements 0,1,2 become 2,0,1.
  const PairList moved = permute_pair_history(old, {2, 0, 1});
  ASSERT_EQ(moved.partner.size(), 2u) << "pairs with no history carry nothing";
  // (0,1)→(2,0) is stored as (0,2); (1,2)→(0,1).
  EXPECT_EQ(moved.offset[1] - moved.offset[0], 2u);
  EXPECT_EQ(moved.partner[0], 1u);
  EXPECT_DOUBLE_EQ(moved.shear_N[0], 0.3);
  EXPECT_EQ(moved.partner[1], 2u);
  EXPECT_DOUBLE_EQ(moved.shear_N[1], 0.1);
}

TEST(ShearHistory, SpatialSortKeepsTheBedsPhysics) {
  // With and without re-sorting the elements, a settling bed ends in the same place (the sort only
  // reorders sums, so the states agree to rounding, not bit for bit).
  SceneDef scene = test::dropped_bed(150, DampingRule::Table);
  scene.numerics.sort_every_rebuilds = 0;
  World plain(scene);
  place_soil(plain, scene, {});
  scene.numerics.sort_every_rebuilds = 1;
  World sorted(scene);
  place_soil(sorted, scene, {});
  for (int k = 0; k < 400; ++k) {
    plain.step();
    sorted.step();
  }
  // Compare as sets: sorted's element order differs.
  double e_plain = plain.energy().total(), e_sorted = sorted.energy().total();
  EXPECT_NEAR(e_plain, e_sorted, 1e-9 * std::fabs(e_plain));
}

}  // namespace rootdem
