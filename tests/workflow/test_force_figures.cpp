// The report's force-chain data (workflow/force_figures.hpp) from a short growth on a small bed: one
// chain-load row per snapshot, tip windows cropped from the force view with one force scale.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "workflow/force_figures.hpp"
#include "sim/scene_toml.hpp"
#include "sim/simulation.hpp"
#include "sim/snapshot_io.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem::workflow {
namespace {

namespace fs = std::filesystem;

class SaveSnapshots : public SimulationObserver {
 public:
  explicit SaveSnapshots(fs::path dir) : dir_(std::move(dir)) {}
  void on_output(const Snapshot& s, std::size_t) override {
    save_snapshot(s, dir_ / "snapshots" / (snapshot_stem(s) + ".snap"));
  }

 private:
  fs::path dir_;
};

TEST(ForceFigures, ChainLoadPerSnapshotAndTipWindows) {
  const auto dir = test::temp_dir("force_figures");
  const SceneDef scene = load_scene(test::tiny_scene_path(),
                                    {parse_override("soil.count=500"), parse_override("consolidation.duration_s=0.2"),
                                     parse_override("root.n0_y_mm=20.0"), parse_override("growth.duration_s=0.004"),
                                     parse_override("output.times_s=[0.0, 0.002, 0.004]"),
                                     parse_override("box.generation_height_mm=70.0")});
  Simulation sim(scene);
  SimulationObserver quiet;
  sim.prepare_bed({}, quiet);
  SaveSnapshots save(dir / "run");
  sim.grow(save);

  const nlohmann::json d = force_figure_data(dir / "run", dir / "crops");
  ASSERT_EQ(d.at("chain_load").size(), 3u);
  std::size_t valid = 0;
  for (const auto& row : d.at("chain_load"))
    if (row.at("valid").get<bool>()) {
      ++valid;
      EXPECT_GT(row.at("normalised_load").get<double>(), 0.0);
      EXPECT_GT(row.at("band_contacts").get<std::size_t>(), 10u);
      EXPECT_NEAR(row.at("cap_max_normal_N").get<double>() / row.at("band_mean_normal_N").get<double>(),
                  row.at("normalised_load").get<double>(), 1e-9);
    }
  EXPECT_GT(valid, 0u) << "the cap touches soil";
  ASSERT_FALSE(d.at("panels").empty());
  EXPECT_GT(d.at("force_scale_N").get<double>(), 0.0);
  for (const auto& p : d.at("panels")) {
    const cv::Mat crop = cv::imread(p.at("png").get<std::string>());
    ASSERT_FALSE(crop.empty());
    const double w_mm = p.at("x1_mm").get<double>() - p.at("x0_mm").get<double>();
    const double h_mm = p.at("y1_mm").get<double>() - p.at("y0_mm").get<double>();
    EXPECT_NEAR(crop.cols, w_mm * kTipStripScalePxPerMm, 1.0);
    EXPECT_NEAR(crop.rows, h_mm * kTipStripScalePxPerMm, 1.0);
    EXPECT_LE(p.at("x0_mm").get<double>(), p.at("cap_x_mm").get<double>());
    EXPECT_GE(p.at("y1_mm").get<double>(), p.at("cap_y_mm").get<double>());
  }
  // A folder without snapshots gives no figures rather than an error.
  EXPECT_TRUE(force_figure_data(dir / "nothing", dir / "crops2").at("panels").empty());
}

}  // namespace
}  // namespace rootdem::workflow
