// Geometric measures of a simulated root and the time-series look-ups, against hand-computed values.
#include <cmath>
#include <gtest/gtest.h>

#include "workflow/report_measure.hpp"
#include "workflow/root_geometry.hpp"

namespace rootdem::workflow {

namespace {

Snapshot root_through(const std::vector<std::pair<double, double>>& centres_mm) {
  Snapshot s;
  s.box_width_mm = 100;
  s.box_height_mm = 100;
  s.surface_y_mm = 90;
  for (const auto& [x, y] : centres_mm) {
    s.root_chain.push_back(static_cast<std::uint32_t>(s.disks.size()));
    s.disks.push_back({float(x), float(y), 0.5f, DiskKind::Root, 0, 0});
  }
  return s;
}

}  // namespace

TEST(RootGeometry, TortuosityAndLateralDeviationOfA345Triangle) {
  // Down 3 mm, then right 4 mm: path 7, chord 5 (tortuosity 1.4); the corner lies 3·4/5 = 2.4 mm
  // from the chord.
  const RootGeometry g = root_geometry(root_through({{10, 80}, {10, 77}, {14, 77}}));
  EXPECT_NEAR(g.path_mm, 7.0, 1e-6);
  EXPECT_NEAR(g.tortuosity, 1.4, 1e-6);
  EXPECT_NEAR(g.lateral_deviation_mm, 2.4, 1e-5);
  EXPECT_TRUE(std::isnan(g.tortuosity_top));  // no interface: no layers
}

TEST(RootGeometry, AStraightRootHasTortuosityOneAndNoDeviation) {
  const RootGeometry g = root_geometry(root_through({{20, 80}, {20, 79}, {20, 78}, {20, 77}}));
  EXPECT_NEAR(g.tortuosity, 1.0, 1e-12);
  EXPECT_NEAR(g.lateral_deviation_mm, 0.0, 1e-12);
}

TEST(RootGeometry, ARootWithoutLengthHasNoTortuosity) {
  // Negative control: one element, or a loop back to the start, has no chord to divide by.
  EXPECT_TRUE(std::isnan(root_geometry(root_through({{20, 80}})).tortuosity));
  EXPECT_TRUE(std::isnan(root_geometry(root_through({{20, 80}, {21, 80}, {20, 80}})).tortuosity));
}

TEST(RootGeometry, LayersSplitAtTheInterface) {
  // Elements at y >= 70 are above the interface: straight down 10 mm; those below bend 3-4-5.
  Snapshot s = root_through({{10, 80}, {10, 75}, {10, 70}, {10, 69}, {10, 66}, {14, 66}});
  s.interface_y_mm = 70;
  const RootGeometry g = root_geometry(s);
  EXPECT_NEAR(g.tortuosity_top, 1.0, 1e-12);
  EXPECT_NEAR(g.tortuosity_bottom, 1.4, 1e-6);
}

TEST(TipDepthAt, NearestSampleAndNothingPastTheEnd) {
  const std::vector<TimeseriesSample> rows = {{0.0, 0, 10, 1.0, 0}, {0.1, 0, 12, 3.0, 0}, {0.2, 0, 14, 6.0, 0}};
  EXPECT_EQ(tip_depth_at(rows, 0.1), 3.0);
  EXPECT_EQ(tip_depth_at(rows, 0.16), 6.0);  // nearer 0.2 than 0.1
  EXPECT_EQ(tip_depth_at(rows, 0.14), 3.0);
  EXPECT_EQ(tip_depth_at(rows, 0.2), 6.0);
  // Negative controls: a run that did not grow that long, and no time series at all.
  EXPECT_FALSE(tip_depth_at(rows, 0.25).has_value());
  EXPECT_FALSE(tip_depth_at({}, 0.0).has_value());
}

}  // namespace rootdem::workflow
