// The Verlet list depends on positions only: not on the number of threads that build it, including
// fewer than asked for (a nested region, OMP_THREAD_LIMIT or OMP_DYNAMIC hands out fewer).
#include <gtest/gtest.h>
#include <omp.h>

#include "sim/pair_list.hpp"
#include "sim/soil_generation.hpp"
#include "sim/world.hpp"
#include "tests/sim/sim_scenes.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

bool same_list(const PairList& a, const PairList& b) {
  return a.offset == b.offset && a.partner == b.partner && a.shear_N == b.shear_N && a.rev_pair == b.rev_pair;
}

// 400 disks placed at random in a 30 × 60 mm box, binned, their list built once.
World placed_world() {
  SceneDef scene = test::narrow_box(400);
  scene.seed = 17;
  scene.numerics.parallel_min_elements = 0;
  World world(scene);
  place_soil(world, scene, {});
  world.rebuild_now();
  return world;
}

PairList build(const World& w, int threads) {
  PairList out;
  build_pair_list(w.particles().state, w.particles().props, w.grid(), w.soil_count(), 2e-3, w.pairs(), out, threads);
  return out;
}

}  // namespace

TEST(PairList, SameListForAnyGrantedThreadCount) {
  const World w = placed_world();
  const PairList one = build(w, 1);
  ASSERT_GT(one.pairs(), 400u);
  EXPECT_TRUE(same_list(one, build(w, 2)));
  EXPECT_TRUE(same_list(one, build(w, 3)));
  // Asked for two threads inside an active region with nesting off: the inner region gets one.
  const int levels = omp_get_max_active_levels();
  omp_set_max_active_levels(1);
  PairList nested;
  int granted = 0, outer = 0;
#pragma omp parallel num_threads(2)
  {
#pragma omp master
    {
      outer = omp_get_num_threads();
      nested = build(w, 2);
#pragma omp parallel num_threads(2)
      {
#pragma omp single
        granted = omp_get_num_threads();
      }
    }
  }
  omp_set_max_active_levels(levels);
  if (outer == 2) {
    EXPECT_EQ(granted, 1) << "the inner region should have got one thread";
  }
  EXPECT_TRUE(same_list(one, nested));
  // The comparison sees a single missing pair (negative control).
  PairList dropped = one;
  dropped.partner.pop_back();
  EXPECT_FALSE(same_list(one, dropped));
}

}  // namespace rootdem
