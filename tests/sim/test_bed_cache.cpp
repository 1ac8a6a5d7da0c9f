// The consolidated bed is stored once and reused bit for bit; a corrupt entry is rebuilt.
#include <fstream>
#include <gtest/gtest.h>

#include "sim/bed_cache.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/bed_folder.hpp"
#include "tests/sim/sim_scenes.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

SceneDef quick_scene() {
  return test::tiny_scene({"soil.count=400", "box.generation_height_mm=60.0", "consolidation.duration_s=0.15", "root.n0_y_mm=15.0"});
}

}  // namespace

TEST(BedCache, ReusedBitForBit) {
  test::BedFolder beds("bedcache");
  const SceneDef scene = quick_scene();
  const auto first = beds.prepared(scene);
  EXPECT_FALSE(first->bed().from_cache);
  ASSERT_TRUE(std::filesystem::exists(bed_path(beds.path(), scene)));
  const auto second = beds.prepared(scene);
  EXPECT_TRUE(second->bed().from_cache);
  EXPECT_EQ(test::state_hash(first->world()), test::state_hash(second->world()));
  EXPECT_DOUBLE_EQ(first->bed().surface_y_m, second->bed().surface_y_m);

  // A different seed is a different bed.
  SceneDef other = scene;
  other.seed = 2;
  EXPECT_NE(bed_key(other), bed_key(scene));
  // Thread count is not part of the key: results do not depend on it.
  other = scene;
  other.numerics.threads = 1;
  EXPECT_EQ(bed_key(other), bed_key(scene));
}

TEST(BedCache, CorruptEntryIsRebuilt) {
  test::BedFolder beds("bedcorrupt");
  const SceneDef scene = quick_scene();
  const auto first = beds.prepared(scene);
  {
    std::fstream f(bed_path(beds.path(), scene), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x7f');
  }
  const auto again = beds.prepared(scene);
  EXPECT_FALSE(again->bed().from_cache);
  EXPECT_EQ(test::state_hash(first->world()), test::state_hash(again->world()));
}

}  // namespace rootdem
