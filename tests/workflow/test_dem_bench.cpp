// `rootdem bench`: the scene it times is the one asked for. --set once applied only to a scene
// file, so on the built-in paper scene it was silently ignored and every bed size timed the paper's.
#include <gtest/gtest.h>

#include "tests/support/temp_dir.hpp"
#include "workflow/dem_bench.hpp"

namespace rootdem::workflow {
namespace {

DemBenchOptions small_paper_bed(const test::TempDir& dir, int soil_count) {
  DemBenchOptions o;
  o.overrides = {"soil.count=" + std::to_string(soil_count), "box.width_mm=30.0", "box.height_mm=40.0", "box.generation_height_mm=40.0",
                 "consolidation.duration_s=0.02", "root.enabled=false"};
  o.threads = 1;
  o.steps = 5;
  o.bed_cache_dir = (dir / "beds").string();
  o.quiet = true;
  return o;
}

TEST(DemBench, OverridesApplyToTheBuiltInPaperScene) {
  test::TempDir dir("dem_bench");
  const nlohmann::json a = run_dem_bench(small_paper_bed(dir, 150));
  const nlohmann::json b = run_dem_bench(small_paper_bed(dir, 250));
  EXPECT_EQ(a.at("particles").get<double>(), 150);
  EXPECT_EQ(b.at("particles").get<double>(), 250);
  EXPECT_EQ(a.at("steps").get<double>(), 5);
}

}  // namespace
}  // namespace rootdem::workflow
