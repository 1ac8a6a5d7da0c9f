// rootdem check / simulate as a user runs them: exit codes, one-line errors, the run files, RSML,
// and a killed run resumed to the same result.
#include <chrono>
#include <csignal>
#include <gtest/gtest.h>
#include "common/json.hpp"
#include <pugixml.hpp>
#include <sys/wait.h>
#include <thread>

#include "tests/support/rootdem_command.hpp"

namespace rootdem {

namespace fs = std::filesystem;
using test::run_rootdem;
using test::source_path;

namespace {

std::vector<std::string> tiny_run(const fs::path& out, const fs::path& beds, double growth_s = 0.03) {
  return {"simulate", source_path("tests/scenes/tiny.toml").string(), "--out", out.string(), "--bed-cache", beds.string(),
          "-q", "--threads", "1",
          "--set", "soil.count=600", "--set", "box.generation_height_mm=70.0", "--set", "consolidation.duration_s=0.12",
          "--set", "root.n0_y_mm=22.0", "--set", "growth.duration_s=" + std::to_string(growth_s),
          "--set", "output.times_s=[0.0, " + std::to_string(growth_s / 2) + ", " + std::to_string(growth_s) + "]",
          "--set", "output.checkpoint_every_s=0.01"};
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST(CheckCommand, ShippedSceneIsWithinItsCriticalStep) {
  const auto r = run_rootdem({"check", source_path("experiments/scenes/paper_uniform.toml").string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("status           ok"), std::string::npos) << r.output;
}

TEST(CheckCommand, PapersTimeStepIsRefusedWithTheNumbers) {
  const auto r = run_rootdem({"check", source_path("experiments/scenes/paper_uniform.toml").string(), "--set", "numerics.dt_s=1e-4"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("dt_s = 0.0001 s exceeds the critical time step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("allowed (0, "), std::string::npos) << r.output;
}

TEST(SimulateCommand, WritesTheRunFiles) {
  const fs::path dir = test::temp_dir("simulate");
  const auto r = run_rootdem(tiny_run(dir / "run", dir / "beds"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"summary.json", "timeseries.csv", "root.csv", "root.rsml", "scene.toml"})
    EXPECT_TRUE(fs::exists(dir / "run" / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "run" / "checkpoint.rdck")) << "a finished run keeps no checkpoint";
  const auto summary = nlohmann::json::parse(test::read_bytes(dir / "run" / "summary.json"));
  for (const char* key : {"root_length_mm", "tip_depth_mm", "steps", "particles", "dt_s", "wall_time_s",
                          "particle_steps_per_s", "fractal_dimension", "status", "render_ms_per_frame",
                          "cap_reaction_depth_slope_N_per_mm", "tortuosity", "lateral_deviation_mm", "stiffenings",
                          "mean_element_time_s", "surface_heave_mm", "energy_ledger_J", "calibration"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["status"], "ok");
  const std::string ts = test::read_bytes(dir / "run" / "timeseries.csv");
  // The contract's columns first, in their order; later ones are appended.
  EXPECT_EQ(ts.substr(0, ts.find('\n')),
            "t_sim_s,t_exp_h,root_length_mm,tip_x_mm,tip_depth_mm,cap_reaction_N,elements,surface_heave_mm,stiffenings,"
            "element_time_s,growth_work_J");
  EXPECT_GE(lines(ts), 4);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "run" / "snapshots"), fs::directory_iterator{}), 3);
  EXPECT_TRUE(fs::exists(dir / "run" / "frames"));

  // RSML 1.0 that parses back, with its unit and one point per root element.
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file((dir / "run" / "root.rsml").c_str()));
  EXPECT_STREQ(doc.select_node("/rsml/metadata/unit").node().text().get(), "mm");
  const auto points = doc.select_nodes("/rsml/scene/plant/root/geometry/polyline/point");
  EXPECT_EQ(points.size(), summary["elements"].get<std::size_t>());
  EXPECT_EQ(doc.select_nodes("//function[@name='diameter']/sample").size(), points.size());
  fs::remove_all(dir);
}

TEST(SimulateCommand, BadInputIsOneLineAndWritesNothing) {
  const fs::path dir = test::temp_dir("badinput");
  auto r = run_rootdem({"simulate", "no-such-scene.toml", "--out", (dir / "a").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find("no-such-scene.toml"), std::string::npos);
  auto args = tiny_run(dir / "b", dir / "beds");
  args.push_back("--set");
  args.push_back("root.growth_rat=1.0");
  r = run_rootdem(args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find("unknown key 'growth_rat'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "b" / "summary.json"));
  args = tiny_run(dir / "c", dir / "beds");
  args.insert(args.end(), {"--set", "numerics.dt_s=1e-4"});
  r = run_rootdem(args);
  EXPECT_EQ(r.exit_code, 2) << "an unstable step is refused before anything runs";
  EXPECT_FALSE(fs::exists(dir / "c" / "summary.json"));
  fs::remove_all(dir);
}

TEST(SimulateCommand, KilledRunResumesToTheSameResult) {
  const fs::path dir = test::temp_dir("kill");
  const double growth = 0.3;
  ASSERT_EQ(run_rootdem(tiny_run(dir / "whole", dir / "beds", growth)).exit_code, 0);

  const int pid = test::start_rootdem(tiny_run(dir / "killed", dir / "beds", growth), dir / "killed.log");
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(dir / "killed" / "checkpoint.rdck") && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  EXPECT_FALSE(fs::exists(dir / "killed" / "summary.json"));

  const auto r = run_rootdem({"simulate", "--resume", "--out", (dir / "killed").string(), "--bed-cache",
                              (dir / "beds").string(), "-q", "--threads", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test::read_bytes(dir / "killed" / "timeseries.csv"), test::read_bytes(dir / "whole" / "timeseries.csv"));
  EXPECT_EQ(test::read_bytes(dir / "killed" / "root.csv"), test::read_bytes(dir / "whole" / "root.csv"));

  const auto again = run_rootdem({"simulate", "--resume", "--out", (dir / "killed").string()});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("already finished"), std::string::npos) << again.output;
  fs::remove_all(dir);
}

}  // namespace rootdem
