// The Verlet list depends on positions only: not on the number of threads that build it, including
// fewer than asked for (a nested region, OMP_THREAD_LIMIT or OMP_DYNAMIC hands out fewer).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>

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

// Every pair i < j with centre distance below r_i + r_j + skin, by testing all pairs: the list the
// cell search must give, whatever path (vector or scalar) tests each candidate.
std::vector<std::vector<std::uint32_t>> all_pairs_within(const World& w, double skin) {
  const auto& s = w.particles().state;
  const auto& r = w.particles().props.radius_m;
  const std::size_t n = w.soil_count();
  std::vector<std::vector<std::uint32_t>> out(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
      const double reach = r[i] + r[j] + skin;
      if (dx * dx + dy * dy < reach * reach) out[i].push_back(static_cast<std::uint32_t>(j));
    }
  return out;
}

bool lists_equal(const PairList& L, const std::vector<std::vector<std::uint32_t>>& expected) {
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const std::vector<std::uint32_t> got(L.partner.begin() + L.offset[i], L.partner.begin() + L.offset[i + 1]);
    if (got != expected[i]) return false;
  }
  return true;
}

}  // namespace

TEST(PairList, EveryPairWithinReachAndNoOther) {
  // A wide skin, on a grid whose cells are sized for it (as World sizes its own): many candidates
  // per stencil row, so the four-at-a-time test and its scalar tail both decide.
  const World w = placed_world();
  const double skin = 2e-3;
  const auto& radii = w.scene().soil.radii_m;
  CellGrid grid;
  grid.configure(w.scene().box.width_m, w.scene().box.height_m, 2.0 * *std::max_element(radii.begin(), radii.end()) + skin);
  grid.bin(w.particles().state.x, w.particles().state.y, w.soil_count());
  PairList list;
  build_pair_list(w.particles().state, w.particles().props, grid, w.soil_count(), skin, w.pairs(), list, 1);
  ASSERT_GT(list.pairs(), 400u);
  // Both ways a candidate is tested occur: stencil rows of four candidates or more (the vector
  // path, where the build has one) and rows whose length leaves a remainder (the scalar tail).
  int long_rows = 0, tails = 0;
  for (std::size_t i = 0; i < w.soil_count(); ++i) {
    const int c = grid.particle_cell()[i], gx = grid.cell_x(c), gy = grid.cell_y(c);
    for (int yy = std::max(0, gy - 1); yy <= std::min(grid.ny() - 1, gy + 1); ++yy) {
      const std::uint32_t len = grid.start(yy * grid.nx() + std::min(grid.nx() - 1, gx + 1) + 1) -
                                grid.start(yy * grid.nx() + std::max(0, gx - 1));
      long_rows += len >= 4;
      tails += len % 4 != 0;
    }
  }
  EXPECT_GT(long_rows, 100);
  EXPECT_GT(tails, 100);
  EXPECT_TRUE(lists_equal(list, all_pairs_within(w, skin)));
  // Negative control: the all-pairs list for a skin 1 % narrower is a different list.
  EXPECT_FALSE(lists_equal(list, all_pairs_within(w, 0.99 * skin)));
}

TEST(PairList, SameListBuiltInsideAnActiveNestedRegion) {
  // With nesting on, the inner team's threads are made for the region and end with it: what they
  // found must be kept where the caller can still read it (the scratch), not in the threads.
  const World w = placed_world();
  const PairList one = build(w, 1);
  const int levels = omp_get_max_active_levels();
  omp_set_max_active_levels(2);
  PairList nested[2];
  PairListScratch scratch[2];
#pragma omp parallel num_threads(2)
  {
    const int t = omp_get_thread_num();
    for (int again = 0; again < 3; ++again)
      build_pair_list(w.particles().state, w.particles().props, w.grid(), w.soil_count(), 2e-3, w.pairs(), nested[t], 2,
                      &scratch[t]);
  }
  omp_set_max_active_levels(levels);
  EXPECT_TRUE(same_list(one, nested[0]));
  EXPECT_TRUE(same_list(one, nested[1]) || omp_get_max_threads() < 2);
}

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
