// `rootdem study flexibility --quick`: four bending stiffnesses over two packings, its files, the
// fit and the drive verdict (label ensemble: Release build only).
#include <filesystem>
#include <gtest/gtest.h>
#include "common/json.hpp"

#include "tests/support/rootdem_command.hpp"

namespace rootdem::test {

TEST(StudyFlexibility, QuickStudyWritesItsChartDataAndFit) {
  const auto dir = temp_dir("study_flexibility");
  const CommandResult r = run_rootdem({"study", "flexibility", "--quick", "--out", (dir / "out").string(),
                                       "--bed-cache", (dir / "beds").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"flexibility.json", "flexibility_points.csv", "flexibility_runs.csv", "flexibility.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  const auto j = nlohmann::json::parse(read_bytes(dir / "out" / "flexibility.json"));
  ASSERT_EQ(j["points"].size(), 4u);
  double previous_eta = 1e300;
  for (const auto& p : j["points"]) {
    EXPECT_EQ(p["tip_force_N"]["n"].get<int>(), 2) << p.dump();
    EXPECT_GT(p["tip_force_N"]["mean"].get<double>(), 0.0);
    EXPECT_LT(p["flexibility"].get<double>(), previous_eta) << "points in order of rising EI";
    previous_eta = p["flexibility"].get<double>();
  }
  EXPECT_TRUE(j["exponential_fit"]["ok"].get<bool>());
  EXPECT_TRUE(j["drive"].contains("limits_the_force"));
  EXPECT_GT(j["drive"]["max_push_N"].get<double>(), 0.0);
}

}  // namespace rootdem::test
