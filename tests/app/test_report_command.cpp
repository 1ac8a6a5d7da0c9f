// rootdem report and rootdem compare on tiny scenes: the JSON validates, checks give real verdicts,
// the exit status tells passed (0) from failed (1) from inconclusive or nothing evaluated (5), bad
// input is one clear line with nothing written, finished runs are reused.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include "common/json.hpp"

#include "tests/support/rootdem_command.hpp"

namespace rootdem {

namespace fs = std::filesystem;
using test::run_rootdem;
using test::with;

namespace {

// The report's cases on the tiny scenes, shrunk like experiments/sweeps/smoke.toml: three seeds so
// every ensemble check can decide, the root-like probe alone for the penetrometer.
std::vector<std::string> tiny_report(const fs::path& out, const fs::path& beds, const std::string& seeds = "3") {
  return {"report", "--out", out.string(), "--bed-cache", beds.string(), "-q", "--seeds", seeds,
          "--scene-uniform", test::source_path("tests/scenes/tiny.toml").string(),
          "--scene-two-layer", test::source_path("tests/scenes/tiny_two_layer.toml").string(),
          "--probes", "1mm_mu0.025",
          "--set", "soil.count=600", "--set", "box.generation_height_mm=70.0", "--set", "consolidation.duration_s=0.12",
          "--set", "root.n0_y_mm=22.0", "--set", "growth.duration_s=0.04", "--set", "output.times_s=[0.0, 0.02, 0.04]"};
}

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(test::read_bytes(p)); }

const nlohmann::json& check_named(const nlohmann::json& report, const std::string& name) {
  for (const auto& c : report["checks"])
    if (c["name"] == name) return c;
  static const nlohmann::json none;
  return none;
}

fs::file_time_type summary_time(const nlohmann::json& report, const fs::path& out, const std::string& c) {
  const auto& run = report["ensembles"][c]["runs"][0];
  return fs::last_write_time(out / run["dir"].get<std::string>() / "summary.json");
}

}  // namespace

TEST(ReportCommand, TinyScenesGiveRealVerdictsAndReRunsReuseTheRuns) {
  const fs::path dir = test::temp_dir("report");
  const fs::path out = dir / "out";
  const auto t0 = std::chrono::steady_clock::now();
  const auto first = run_rootdem(with(tiny_report(out, dir / "beds"), {"--cases", "uniform,penetrometer"}));
  const double first_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string text = test::read_bytes(out / "report.json");
  ASSERT_FALSE(text.empty()) << first.output;
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find(": nan"), std::string::npos) << text.substr(std::min(text.size(), text.find(": nan")), 200);
  const auto r = read_json(out / "report.json");
  // The exit status says what report.json's verdict says.
  const int failed = r["checks_failed"].get<int>();
  const int expected_exit = failed > 0 ? 1 : r["checks_inconclusive"].get<int>() > 0 ? 5 : 0;
  EXPECT_EQ(first.exit_code, expected_exit) << first.output;
  EXPECT_EQ(r["exit_status"].get<int>(), expected_exit);
  ASSERT_TRUE(r["checks"].is_array());
  for (const auto& c : r["checks"]) {
    for (const char* k : {"name", "kind", "value", "expected", "tolerance", "passed", "skipped"}) EXPECT_TRUE(c.contains(k)) << k << " in " << c;
    const std::string kind = c["kind"];
    EXPECT_TRUE(kind == "calibrated" || kind == "validation" || kind == "consistency") << c;
    if (kind == "calibrated") EXPECT_TRUE(c["passed"].is_null()) << c;
    if (c["skipped"].get<bool>()) EXPECT_TRUE(c["passed"].is_null() && c.contains("skip_reason")) << c;
  }
  // Real verdicts, not skips: every check of the cases run is decided on three seeds.
  for (const char* name : {"koch_curve_dimension", "uniform_root_is_not_a_line", "uniform_cap_reaction_rises_with_depth",
                           "penetrometer_1mm_mu0.025_resistance_rises_with_depth", "penetrometer_stall_depth_prediction",
                           "photo_pipeline_vs_mask_dimension"}) {
    const auto& c = check_named(r, name);
    ASSERT_FALSE(c.is_null()) << name;
    EXPECT_FALSE(c["skipped"].get<bool>()) << c;
    EXPECT_TRUE(c["passed"].is_boolean()) << c;
  }
  EXPECT_TRUE(check_named(r, "koch_curve_dimension")["passed"].get<bool>());
  // The two-layer case's checks are listed as not requested (the controls run it, label ensemble).
  EXPECT_EQ(check_named(r, "two_layer_bottom_meanders_more")["inconclusive"], false);
  EXPECT_TRUE(check_named(r, "two_layer_bottom_meanders_more")["skipped"].get<bool>());
  // A probe left out by --probes is listed as not requested, never as passed.
  const auto& slow = check_named(r, "penetrometer_1mm_mu0.5_slow_resistance_rises_with_depth");
  EXPECT_TRUE(slow["skipped"].get<bool>() && slow["passed"].is_null() && !slow["inconclusive"].get<bool>()) << slow;
  for (const char* k : {"dimension_table", "stages", "provenance", "figures", "ensembles", "penetrometer", "total_wall_time_s",
                        "checks_skipped", "checks_inconclusive", "verdict", "summary"})
    EXPECT_TRUE(r.contains(k)) << k;
  EXPECT_TRUE(r["provenance"]["libraries"].contains("opencv"));
  ASSERT_TRUE(r["ensembles"].contains("uniform"));
  EXPECT_EQ(r["ensembles"]["uniform"]["finished"].get<int>(), 3);
  EXPECT_EQ(r["penetrometer"]["probes"].size(), 1u);
  EXPECT_TRUE(fs::exists(out / "report.html"));
  for (const auto& f : r["figures"]) EXPECT_TRUE(fs::exists(out / f["file"].get<std::string>())) << f;
  EXPECT_GE(r["figures"].size(), 5u);  // strip, growth, cap reaction, log-log, penetrometer
  EXPECT_NE(test::read_bytes(out / "report.html").find("Calibrated quantities"), std::string::npos);

  // Again, every check left out: nothing evaluated is exit 5 and says so, never "passed".
  const auto before = summary_time(r, out, "uniform");
  const auto t1 = std::chrono::steady_clock::now();
  const auto none = run_rootdem(with(tiny_report(out, dir / "beds"), {"--cases", "uniform", "--skip-check", "all", "--no-figures"}));
  const double second_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  EXPECT_EQ(none.exit_code, 5) << none.output;
  EXPECT_NE(none.output.find("NOTHING EVALUATED"), std::string::npos) << none.output;
  const auto again = read_json(out / "report.json");
  EXPECT_EQ(again["verdict"], "nothing evaluated");
  EXPECT_EQ(again["checks_failed"].get<int>(), 0);
  EXPECT_EQ(again["checks_evaluated"].get<int>(), 0);
  ASSERT_EQ(again["ensembles"]["uniform"]["runs"].size(), 3u);
  for (const auto& run : again["ensembles"]["uniform"]["runs"]) EXPECT_TRUE(run["reused"].get<bool>());
  EXPECT_EQ(summary_time(again, out, "uniform"), before);

  // Two seeds (reused) cannot decide a 95 % interval: inconclusive, exit 5.
  const auto two = run_rootdem(with(tiny_report(out, dir / "beds", "2"), {"--cases", "uniform", "--no-figures"}));
  const auto few = read_json(out / "report.json");
  if (few["checks_failed"].get<int>() == 0) {
    EXPECT_EQ(two.exit_code, 5) << two.output;
    EXPECT_NE(two.output.find("INCONCLUSIVE"), std::string::npos) << two.output;
  } else {
    EXPECT_EQ(two.exit_code, 1) << two.output;  // the Koch check or the photo pipeline failed outright
  }
  EXPECT_TRUE(check_named(few, "uniform_root_is_not_a_line")["inconclusive"].get<bool>());
  std::printf("  first report %.1f s, re-run %.1f s\n", first_s, second_s);
  fs::remove_all(dir);
}

TEST(ReportCommand, AFailingCheckGivesExitOneAfterWritingTheReport) {
  const fs::path dir = test::temp_dir("reportfail");
  // A study folder as `rootdem study` leaves it: its chart is copied, its headline numbers shown.
  fs::create_directories(dir / "studies" / "stability");
  std::ofstream(dir / "studies" / "stability" / "stability.json") << R"({"predicted_critical_dt_s": 9.8e-05, "measured_blowup_dt_s": 0.0001, "rows": [1, 2]})";
  std::ofstream(dir / "studies" / "stability" / "chart.png") << "not really a png";
  // The root without soil contacts grows as a straight line: "not a line" must fail.
  const auto r = run_rootdem(with(tiny_report(dir / "out", dir / "beds"),
                                  {"--cases", "uniform", "--studies", (dir / "studies").string(), "--no-figures",
                                   "--set", "controls.root_soil_contacts=false",
                                   // Through no soil the root grows ~2 m/s: stop before it meets the floor.
                                   "--set", "growth.duration_s=0.006", "--set", "output.times_s=[0.0, 0.003, 0.006]"}));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("CHECKS FAILED"), std::string::npos) << r.output;
  const auto j = read_json(dir / "out" / "report.json");
  EXPECT_GE(j["checks_failed"].get<int>(), 1);
  EXPECT_EQ(check_named(j, "uniform_root_is_not_a_line")["passed"], false) << check_named(j, "uniform_root_is_not_a_line");
  EXPECT_TRUE(fs::exists(dir / "out" / "report.html"));
  EXPECT_DOUBLE_EQ(j["studies"]["stability"]["headline"]["predicted_critical_dt_s"].get<double>(), 9.8e-05);
  EXPECT_FALSE(j["studies"]["stability"]["headline"].contains("rows"));
  EXPECT_TRUE(fs::exists(dir / "out" / "studies" / "stability_chart.png"));
  EXPECT_NE(test::read_bytes(dir / "out" / "report.html").find("measured_blowup_dt_s"), std::string::npos);
  // Two-layer and penetrometer checks are listed as not requested with --cases uniform, not failed.
  for (const auto& c : j["checks"]) {
    const std::string name = c["name"];
    if (name.rfind("two_layer", 0) == 0 || name.rfind("penetrometer", 0) == 0) {
      EXPECT_TRUE(c["skipped"].get<bool>()) << c;
      EXPECT_FALSE(c["inconclusive"].get<bool>()) << c;
    }
  }
  fs::remove_all(dir);
}

TEST(ReportCommand, BadInputIsOneClearLineAndWritesNothing) {
  const fs::path dir = test::temp_dir("reportbad");
  struct Case {
    std::vector<std::string> extra;
    std::string says;
  };
  const std::vector<Case> cases{
      {{"--photos", (dir / "no-such-folder").string()}, "--photos"},
      {{"--cases", "mud"}, "allowed uniform, two_layer, penetrometer"},
      {{"--probes", "2mm"}, "allowed 1mm_mu0.5"},
      {{"--probe-set", "penetrometer.nonsense=1"}, "nonsense"},
      {{"--seeds", "0"}, "--seeds"},
      {{"--seeds", "1000"}, "--seeds"},
      {{"--set", "soil.nonsense=1"}, "nonsense"},
  };
  for (const auto& c : cases) {
    auto args = tiny_report(dir / "out", dir / "beds");
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    const auto r = run_rootdem(args);
    EXPECT_NE(r.exit_code, 0) << c.says;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << c.says << ": " << r.output;
  }
  fs::remove_all(dir);
}

TEST(CompareCommand, WritesTheSideBySideFigureAndItsNumbers) {
  const fs::path dir = test::temp_dir("compare");
  const auto sim = run_rootdem({"simulate", test::source_path("tests/scenes/tiny.toml").string(), "--out", (dir / "run").string(),
                                "-q", "--bed-cache", (dir / "beds").string(), "--set", "soil.count=600", "--set",
                                "box.generation_height_mm=70.0", "--set", "consolidation.duration_s=0.12", "--set",
                                "root.n0_y_mm=22.0", "--set", "growth.duration_s=0.02", "--set", "output.times_s=[0.0, 0.02]"});
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  // The "photograph": the run's own photo-like frame, so the test needs no photo folder.
  fs::path frame;
  for (const auto& e : fs::directory_iterator(dir / "run" / "frames"))
    if (e.path().string().find("0.0200s") != std::string::npos && e.path().string().find("_photo") != std::string::npos) frame = e.path();
  ASSERT_FALSE(frame.empty());
  const auto r = run_rootdem({"compare", (dir / "run").string(), frame.string(), "--out", (dir / "cmp").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "cmp" / "compare.png"));
  const auto j = read_json(dir / "cmp" / "compare.json");
  EXPECT_TRUE(j["simulation"]["exact_mask"]["fractal_dimension"].is_number());
  EXPECT_TRUE(j["photo"].contains("fractal_dimension"));
  const auto bad = run_rootdem({"compare", (dir / "run").string(), (dir / "missing.jpg").string(), "--out", (dir / "cmp2").string()});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("PHOTO"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "cmp2"));
  fs::remove_all(dir);
}

}  // namespace rootdem
