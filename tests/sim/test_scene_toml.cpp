// Scene files: every mistake is refused with the file, the line, the key and the allowed range.
#include <cmath>
#include <gtest/gtest.h>
#include <utility>

#include "common/error.hpp"
#include "sim/scene_toml.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

std::string error_of(const std::string& text, const std::vector<SceneOverride>& o = {}) {
  try {
    parse_scene_text(text, "bad.toml", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneToml, ShippedScenesLoad) {
  for (const char* name : {"experiments/scenes/paper_uniform.toml", "experiments/scenes/paper_two_layer.toml",
                           "tests/scenes/tiny.toml"}) {
    const SceneDef s = load_scene(std::filesystem::path(ROOTDEM_SOURCE_DIR) / name);
    EXPECT_GT(s.soil.count, 0u) << name;
  }
  const SceneDef u = load_scene(std::filesystem::path(ROOTDEM_SOURCE_DIR) / "experiments/scenes/paper_uniform.toml");
  EXPECT_EQ(u.soil.count, 28258u);
  EXPECT_DOUBLE_EQ(u.soil.radii_m[2], 0.3e-3);
  EXPECT_DOUBLE_EQ(u.box.thickness_m, 0.010);
  EXPECT_DOUBLE_EQ(u.contacts.soil_soil.cn_Ns_m, 0.568104);
}

TEST(SceneToml, UnknownKeyNamesKeyFileAndLine) {
  const std::string msg = error_of("[soil]\ncount = 10\nradius_mm = 1.0\n");
  EXPECT_NE(msg.find("bad.toml:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'radius_mm'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[soil]"), std::string::npos) << msg;
}

TEST(SceneToml, UnknownSectionIsRefused) {
  const std::string msg = error_of("[sol]\ncount = 10\n");
  EXPECT_NE(msg.find("unknown key 'sol'"), std::string::npos) << msg;
}

TEST(SceneToml, OutOfRangeNamesTheRange) {
  const std::string msg = error_of("[numerics]\ndt_s = -1.0\n");
  EXPECT_NE(msg.find("dt_s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range, allowed (0, 1]"), std::string::npos) << msg;
  EXPECT_NE(error_of("[soil]\nradii_mm = [1.0, -0.5]\n").find("radii_mm[1]"), std::string::npos);
  EXPECT_NE(error_of("[contacts.soil_soil]\nmu = 20\n").find("mu"), std::string::npos);
}

TEST(SceneToml, WrongTypeIsRefused) {
  EXPECT_NE(error_of("[soil]\ncount = \"many\"\n").find("must be an integer"), std::string::npos);
  EXPECT_NE(error_of("[root]\nenabled = 1\n").find("must be true or false"), std::string::npos);
  EXPECT_NE(error_of("[contacts]\ndamping = \"magic\"\n").find("allowed \"table\""), std::string::npos);
}

TEST(SceneToml, SyntaxErrorNamesTheLine) {
  const std::string msg = error_of("[soil]\ncount = = 3\n");
  EXPECT_NE(msg.find("bad.toml:2"), std::string::npos) << msg;
}

TEST(SceneToml, LayerFractionsMustSumToOne) {
  const std::string msg = error_of("[[soil.layers]]\nfraction = 0.5\n[[soil.layers]]\nfraction = 0.4\n");
  EXPECT_NE(msg.find("fractions sum to"), std::string::npos) << msg;
}

TEST(SceneToml, OverridesApplyByDottedKey) {
  const SceneDef s = parse_scene_text("[soil]\ncount = 10\n", "x.toml",
                                      {parse_override("soil.count=20"), parse_override("numerics.dt_s=1e-5")});
  EXPECT_EQ(s.soil.count, 20u);
  EXPECT_DOUBLE_EQ(s.numerics.dt_s, 1e-5);
  EXPECT_NE(error_of("", {parse_override("soil.cont=3")}).find("unknown key 'cont'"), std::string::npos);
  EXPECT_THROW(parse_override("nonsense"), InputError);
}

TEST(SceneToml, UnitsAreConvertedToSI) {
  const SceneDef s = parse_scene_text("[box]\nwidth_mm = 100.0\n[soil]\nreference_density_g_cm3 = 2.0\n", "x.toml");
  EXPECT_DOUBLE_EQ(s.box.width_m, 0.1);
  EXPECT_DOUBLE_EQ(s.soil.reference_density_kg_m3, 2000.0);
}

TEST(SceneToml, CalibrationTableIsReadStrictly) {
  const std::string ok = R"([root]
virtual_spring_kn_N_m = 500.0

[[calibration]]
constant = "root.virtual_spring_kn_N_m"
quantity = "tip_depth_mm"
at_t_sim_s = 0.20
target = [150.0, 200.0]

[[calibration]]
constant = "root.virtual_spring_kn_N_m"
quantity = "min_tip_depth_mm"
target = [0.0, 1000.0]
)";
  const SceneDef s = parse_scene_text(ok, "cal.toml");
  ASSERT_EQ(s.calibration.size(), 2u);
  EXPECT_EQ(s.calibration[0].constant, "root.virtual_spring_kn_N_m");
  EXPECT_EQ(s.calibration[0].quantity, "tip_depth_mm");
  ASSERT_TRUE(s.calibration[0].at_t_sim_s);
  EXPECT_DOUBLE_EQ(*s.calibration[0].at_t_sim_s, 0.20);
  EXPECT_DOUBLE_EQ(s.calibration[0].target[0], 150.0);
  EXPECT_DOUBLE_EQ(s.calibration[0].target[1], 200.0);
  EXPECT_FALSE(s.calibration[1].at_t_sim_s) << "a whole-run quantity";
  // Each bad entry is refused with its reason.
  const std::string head = "[root]\nvirtual_spring_kn_N_m = 500.0\n[[calibration]]\n";
  const std::string spring = "constant = \"root.virtual_spring_kn_N_m\"\n";
  const std::pair<std::string, const char*> refused[] = {
      {"constant = \"root.nope\"\nquantity = \"tip_depth_mm\"\ntarget = [1.0, 2.0]\n", "is not a key this scene sets"},
      {spring + "quantity = \"Tip Depth\"\ntarget = [1.0, 2.0]\n", "is not a summary.json number"},
      {spring + "quantity = \"tortuosity\"\nat_t_sim_s = 0.1\ntarget = [1.0, 2.0]\n", "timeseries.csv column"},
      {spring + "quantity = \"tip_depth_mm\"\ntarget = [2.0, 1.0]\n", "low <= high"},
      {spring + "quantity = \"tip_depth_mm\"\n", "target"},
      {spring + "quantity = \"tip_depth_mm\"\ntarget = [1.0, 2.0, 3.0]\n", "target"},
      {spring + "quantity = \"tip_depth_mm\"\ntarget = [1.0, 2.0]\nunit = \"mm\"\n", "unknown key 'unit'"},
      {spring + "quantity = \"tip_depth_mm\"\nat_t_sim_s = 1.0e5\ntarget = [1.0, 2.0]\n", "at_t_sim_s"},
  };
  for (const auto& [entry, reason] : refused) EXPECT_NE(error_of(head + entry).find(reason), std::string::npos) << entry;
}

TEST(SceneToml, ShippedScenesCalibrateEachFreeConstantOnANamedQuantity) {
  for (const char* name : {"experiments/scenes/paper_uniform.toml", "experiments/scenes/paper_two_layer.toml"}) {
    const SceneDef s = load_scene(std::filesystem::path(ROOTDEM_SOURCE_DIR) / name);
    EXPECT_FALSE(s.calibration.empty()) << name;
    for (const auto& c : s.calibration) EXPECT_FALSE(c.quantity.empty()) << name << " " << c.constant;
  }
}

TEST(SceneToml, FramesAreLabelledWithTheHoursOfTable2) {
  // Table 2: t_sim = t_exp / 905 h/s. Every frame of the paper scenes lands on the growth step
  // nearest its time and reads, to the tenth of an hour, as the photograph's hour.
  for (const char* name : {"experiments/scenes/paper_uniform.toml", "experiments/scenes/paper_two_layer.toml"}) {
    const SceneDef s = load_scene(std::filesystem::path(ROOTDEM_SOURCE_DIR) / name);
    ASSERT_EQ(s.output.times_s.size(), kTable2ExperimentHours.size()) << name;
    const double dt = s.numerics.growth_step_s();
    for (std::size_t k = 0; k < kTable2ExperimentHours.size(); ++k) {
      const double on_step = std::round(s.output.times_s[k] / dt) * dt;
      EXPECT_NEAR(on_step * s.time_scale.exp_h_per_sim_s, kTable2ExperimentHours[k], 0.05) << name << " frame " << k;
    }
  }
  EXPECT_EQ(default_scene().output.times_s.size(), kTable2ExperimentHours.size());
  EXPECT_NEAR(default_scene().output.times_s[1], 11.5 / 905, 1e-15) << "the default scene has Table 2's times too";
}

}  // namespace rootdem
