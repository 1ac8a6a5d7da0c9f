// Negative and positive controls of the validation report's checks (CTest label `ensemble`,
// Release build only). Each runs `rootdem report` on a small scene — tiny.toml deepened to a
// 40 mm × 100 mm bed — in a deliberately wrong variant that the check must fail (negative control)
// or a variant built to have the property that it must pass (positive control), and reads the
// verdict from report.json. A check that passes its negative control, or fails its positive one,
// cannot tell a scientist anything.
#include <gtest/gtest.h>

#include "common/json.hpp"

#include "tests/support/rootdem_command.hpp"

namespace rootdem {

namespace fs = std::filesystem;
using test::run_rootdem;
using test::with;

namespace {

// Consolidated beds shared by every control (the variants change nothing the bed depends on).
fs::path shared_beds() {
  const fs::path dir = fs::temp_directory_path() / "rootdem-controls-beds";
  fs::create_directories(dir);
  return dir;
}

// The controls' scene: tiny.toml with a 100 mm deep bed (2,400 disks), the root 14 mm under the
// surface, 0.16 s of growth; two-layer: the same with tiny_two_layer.toml's springs.
std::vector<std::string> controls_report(const fs::path& out, const std::string& cases, int seeds = 4) {
  return {"report", "--out", out.string(), "--bed-cache", shared_beds().string(), "-q", "--no-figures",
          "--seeds", std::to_string(seeds), "--cases", cases, "--jobs", "2",
          "--scene-uniform", test::source_path("tests/scenes/tiny.toml").string(),
          "--scene-two-layer", test::source_path("tests/scenes/tiny_two_layer.toml").string(),
          "--set", "soil.count=2400", "--set", "box.height_mm=120.0", "--set", "box.generation_height_mm=240.0",
          "--set", "consolidation.duration_s=0.4", "--set", "root.n0_y_mm=90.0",
          "--set", "growth.duration_s=0.16", "--set", "output.times_s=[0.0, 0.16]"};
}

struct Verdict {
  nlohmann::json check;
  int exit_code = -1;
  std::string output;
};

// Runs the report (unless `args` is empty: reads the last one) and picks one check from report.json.
Verdict verdict_of(const std::vector<std::string>& args, const fs::path& out, const std::string& check) {
  Verdict v;
  if (!args.empty()) {
    const auto r = run_rootdem(args);
    v.exit_code = r.exit_code;
    v.output = r.output;
  }
  const fs::path json = out / "report.json";
  if (!fs::exists(json)) return v;
  const auto report = nlohmann::json::parse(test::read_bytes(json));
  for (const auto& c : report["checks"])
    if (c["name"] == check) v.check = c;
  return v;
}

// The check was evaluated (not skipped) and came out `passed`.
void expect_verdict(const Verdict& v, bool passed) {
  ASSERT_FALSE(v.check.is_null()) << v.output;
  ASSERT_FALSE(v.check["skipped"].get<bool>()) << v.check.dump(1);
  ASSERT_TRUE(v.check["passed"].is_boolean()) << v.check.dump(1);
  EXPECT_EQ(v.check["passed"].get<bool>(), passed) << v.check.dump(1);
  std::printf("  %s: value %s, CI %s, margin %s -> %s\n", v.check["name"].get<std::string>().c_str(),
              v.check["value"].dump().c_str(), v.check["ci95"].dump().c_str(), v.check["margin"].dump().c_str(),
              passed ? "pass" : "fail");
}

}  // namespace

TEST(Controls, RootWithoutSoilContactsIsALine) {
  // One report, two negative controls: a root that meets no grain grows as a line with no reaction.
  const fs::path dir = test::temp_dir("ctl-line");
  // Through no soil the root grows about 2 m/s: 0.03 s keeps it clear of the floor, where it would
  // buckle against the wall and stop being a line for a reason the control is not about.
  const auto args = with(controls_report(dir / "out", "uniform"), {"--set", "controls.root_soil_contacts=false", "--set",
                                                                    "growth.duration_s=0.03", "--set", "output.times_s=[0.0, 0.03]"});
  const auto v = verdict_of(args, dir / "out", "uniform_root_is_not_a_line");
  expect_verdict(v, false);
  EXPECT_EQ(v.exit_code, 1) << v.output;
  expect_verdict(verdict_of({}, dir / "out", "uniform_cap_reaction_rises_with_depth"), false);
  fs::remove_all(dir);
}

TEST(Controls, CoilingRootIsNotALine) {
  // Positive control: without bending stiffness the chain of central springs buckles into coils
  // under the growth spring's push (experiments/coiling); within 0.05 s of growth the four roots
  // reached tortuosity 4.6–7.9 (D − D_line +0.053 [0.015, 0.092] when this control was set).
  // Six runs, not four: when the soil list stopped counting the root's motion (2026-12-17) the
  // trajectories changed bit by bit, and four runs gave differences of +0.25, +0.11, +0.064 and
  // +0.074, all positive but with a t interval of [-0.015, +0.262] over four values. A control
  // that one changed trajectory can flip has too few runs.
  const fs::path dir = test::temp_dir("ctl-coil");
  const auto v = verdict_of(with(controls_report(dir / "out", "uniform", 6),
                                 {"--set", "root.growth_reaction=\"neighbour\"", "--set", "root.anchor_mature=false",
                                  "--set", "root.bending_stiffness_N_m2=0.0", "--set", "growth.duration_s=0.05", "--set",
                                  "output.times_s=[0.0, 0.05]"}),
                            dir / "out", "uniform_root_is_not_a_line");
  expect_verdict(v, true);
  fs::remove_all(dir);
}

TEST(Controls, CapReactionWithoutGravityHasNoTrend) {
  const fs::path dir = test::temp_dir("ctl-nograv");
  const auto v = verdict_of(with(controls_report(dir / "out", "uniform"), {"--set", "controls.gravity_after_consolidation=false"}),
                            dir / "out", "uniform_cap_reaction_rises_with_depth");
  expect_verdict(v, false);
  fs::remove_all(dir);
}

TEST(Controls, CapReactionRisesInABedHeavierWithDepth) {
  // Positive control: a bed whose density doubles every 25 mm (1, 2, 4, 8 g/cm³, springs scaled to
  // keep each pair's natural frequency), so the soil resists harder the deeper the cap is. The root
  // (the tiny scene's spring, 0.14–0.49 N) crosses the light top freely and is held back below, where
  // its spring spends longer compressed near d_c: its mean push, and the soil's reaction, rise with
  // depth (+0.0021 [0.0001, 0.0041] N/mm, all six per-run slopes positive, when this control was set).
  // Ten runs, not six: six left the interval's low end at +0.0001-0.0002 N/mm, and beds changed at the
  // bit level (a skin rule tried on 2026-12-18) made it fail. Ten give +0.0019 [0.0010, 0.0028].
  // A weak spring in the uniform bed was tried first and does not work on the momentum-conserving
  // root: held back, it turns aside instead of pushing on (tip 13–28 mm deep over 0.16 s; slope
  // +0.0018 [-0.0006, 0.0042]; experiments/REPORT.md).
  const fs::path dir = test::temp_dir("ctl-heavier");
  const auto v = verdict_of(with(controls_report(dir / "out", "uniform", 10),
                                 {"--set", "soil.stiffness_rule=\"keep_pair_frequency\"", "--set",
                                  "soil.layers=[{name=\"a\", density_g_cm3=1.0, fraction=0.25}, {name=\"b\", density_g_cm3=2.0, fraction=0.25}, "
                                  "{name=\"c\", density_g_cm3=4.0, fraction=0.25}, {name=\"d\", density_g_cm3=8.0, fraction=0.25}]"}),
                            dir / "out", "uniform_cap_reaction_rises_with_depth");
  expect_verdict(v, true);
  fs::remove_all(dir);
}

TEST(Controls, OneDensityHasNoLayerDifference) {
  // Both layers at 2.0 g/cm³, and the uniform reference at 2.0 too: the interface is a depth, not a
  // change of soil. (Within one root, the deeper window meanders more even so: that is why the check
  // subtracts the uniform roots' windows at the same depth.) 0.1 s of growth, the interface a quarter
  // of the bed down: 5 of the 6 two-layer roots and all 6 uniform ones give windows, 3 of each being
  // needed. With the interface at 35 % the control sat on that threshold (3 of 6, and 2 of 6 once the
  // beds changed at the bit level), where it was skipped, not failed.
  const fs::path dir = test::temp_dir("ctl-onedens");
  const auto v = verdict_of(with(controls_report(dir / "out", "uniform,two_layer", 6),
                                 {"--set", "soil.layers=[{name=\"u\", density_g_cm3=2.0, fraction=1.0}]", "--set",
                                  "growth.duration_s=0.1", "--set", "output.times_s=[0.0, 0.1]", "--two-layer-set",
                                  "soil.layers=[{name=\"top\", density_g_cm3=2.0, fraction=0.25}, {name=\"bottom\", density_g_cm3=2.0, fraction=0.75}]"}),
                            dir / "out", "two_layer_bottom_meanders_more");
  expect_verdict(v, false);
  fs::remove_all(dir);
}

// Both penetrometer controls drive the probe at 70 mm/s: at the tiny scene's 700 mm/s a weightless
// bed still gave a rise (+4.5e-4 [3.4e-4, 5.5e-4] N/mm, four beds: grains the probe has set moving
// pile up ahead of it), which is the probe's speed, not the soil's weight. At 70 mm/s: gravity off
// −3.6e-5 [−4.0e-5, −3.2e-5], gravity on +3.1e-3 [2.0e-3, 4.2e-3].
TEST(Controls, PenetrometerWithoutGravityHasNoTrend) {
  const fs::path dir = test::temp_dir("ctl-pen-nograv");
  const auto v = verdict_of(with(controls_report(dir / "out", "penetrometer"),
                                 {"--probes", "1mm_mu0.5", "--probe-set", "penetrometer.speed_mm_s=70.0", "--set",
                                  "controls.gravity_after_consolidation=false"}),
                            dir / "out", "penetrometer_1mm_mu0.5_resistance_rises_with_depth");
  expect_verdict(v, false);
  fs::remove_all(dir);
}

TEST(Controls, PenetrometerResistanceRisesWithDepth) {
  // Positive control: the same probe in the same beds with gravity on.
  const fs::path dir = test::temp_dir("ctl-pen");
  const auto v = verdict_of(with(controls_report(dir / "out", "penetrometer"),
                                 {"--probes", "1mm_mu0.5", "--probe-set", "penetrometer.speed_mm_s=70.0"}),
                            dir / "out",
                            "penetrometer_1mm_mu0.5_resistance_rises_with_depth");
  expect_verdict(v, true);
  fs::remove_all(dir);
}

// A root whose growth spring is weak enough to be stopped inside the small bed: 100 N/m, at most
// 150 N/m, stiffened every 5 ms; at its stiffest it still pushes 0.05 N when an element completes.
std::vector<std::string> weak_spring() {
  return {"--probes", "1mm_mu0.025", "--set", "root.virtual_spring_kn_N_m=100.0", "--set", "root.max_virtual_spring_kn_N_m=150.0",
          "--set", "root.stall_time_s=0.005"};
}

TEST(Controls, StallPredictionHoldsForAWeakSpring) {
  // Positive control: the roots must stall where the root-like probe meets the spring's push.
  const fs::path dir = test::temp_dir("ctl-stall");
  const auto v = verdict_of(with(controls_report(dir / "out", "uniform,penetrometer", 6), weak_spring()), dir / "out",
                            "penetrometer_stall_depth_prediction");
  expect_verdict(v, true);
  fs::remove_all(dir);
}

TEST(Controls, StallPredictionFromTheWrongProbeFails) {
  // The same roots against a 10 mm probe's curve: it reaches the spring's push a few millimetres
  // down, where the 1 mm roots still grow on, so the prediction is contradicted.
  const fs::path dir = test::temp_dir("ctl-stall-wrong");
  const auto v = verdict_of(with(with(controls_report(dir / "out", "uniform,penetrometer", 6), weak_spring()),
                                 {"--probe-set", "penetrometer.diameter_mm=10.0"}),
                            dir / "out", "penetrometer_stall_depth_prediction");
  expect_verdict(v, false);
  fs::remove_all(dir);
}

}  // namespace rootdem
