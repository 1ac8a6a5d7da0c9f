// The consolidated bed is stored once and reused bit for bit; a corrupt entry is rebuilt.
#include <fstream>
#include <gtest/gtest.h>

#include "sim/bed_cache.hpp"
#include "sim/scene_toml.hpp"
#include "sim/simulation.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

SceneDef quick_scene() {
  return load_scene(test::tiny_scene_path(), {parse_override("soil.count=400"), parse_override("box.generation_height_mm=60.0"),
                                             parse_override("consolidation.duration_s=0.15"), parse_override("root.n0_y_mm=15.0")});
}

}  // namespace

TEST(BedCache, ReusedBitForBit) {
  const auto dir = test::temp_dir("bedcache");
  const SceneDef scene = quick_scene();
  SimulationObserver quiet;
  Simulation first(scene);
  first.prepare_bed(dir, quiet);
  EXPECT_FALSE(first.bed().from_cache);
  ASSERT_TRUE(std::filesystem::exists(bed_path(dir, scene)));
  Simulation second(scene);
  second.prepare_bed(dir, quiet);
  EXPECT_TRUE(second.bed().from_cache);
  EXPECT_EQ(test::state_hash(first.world()), test::state_hash(second.world()));
  EXPECT_DOUBLE_EQ(first.bed().surface_y_m, second.bed().surface_y_m);

  // A different seed is a different bed.
  SceneDef other = scene;
  other.seed = 2;
  EXPECT_NE(bed_key(other), bed_key(scene));
  // Thread count is not part of the key: results do not depend on it.
  other = scene;
  other.numerics.threads = 1;
  EXPECT_EQ(bed_key(other), bed_key(scene));
  std::filesystem::remove_all(dir);
}

TEST(BedCache, CorruptEntryIsRebuilt) {
  const auto dir = test::temp_dir("bedcorrupt");
  const SceneDef scene = quick_scene();
  SimulationObserver quiet;
  Simulation first(scene);
  first.prepare_bed(dir, quiet);
  {
    std::fstream f(bed_path(dir, scene), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x7f');
  }
  Simulation again(scene);
  again.prepare_bed(dir, quiet);
  EXPECT_FALSE(again.bed().from_cache);
  EXPECT_EQ(test::state_hash(first.world()), test::state_hash(again.world()));
  std::filesystem::remove_all(dir);
}

}  // namespace rootdem
