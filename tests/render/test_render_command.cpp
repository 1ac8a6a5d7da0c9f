// `rootdem render RUN_DIR --out DIR`: re-renders saved snapshots; bad input is a one-line error with a
// non-zero exit and no frames written.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include "common/json.hpp"
#include <opencv2/imgcodecs.hpp>
#include <sys/wait.h>

#include "render/synthetic_bed.hpp"
#include "tests/support/render_builders.hpp"
#include "tests/support/rootdem_command.hpp"
#include "sim/snapshot_io.hpp"

namespace rootdem::render {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::string quoted(const fs::path& p) {
  std::string q = "'";
  q += p.string();
  q += '\'';
  return q;
}

using Result = test::CommandResult;
Result run_shell(const std::string& args) { return test::run_rootdem_shell(args); }

// Contacts between each disk and the next one, forces rising along the list, as a stand-in for
// a bed's contacts (rendering and export do not check the geometry).
void add_chain_contacts(Snapshot& s) {
  for (std::uint32_t i = 0; i + 1 < s.disks.size(); ++i) {
    SnapshotContact c;
    c.a = i;
    c.b = i + 1;
    c.normal_N = 0.001f * float(i % 100);
    s.contacts.push_back(c);
  }
  for (auto& d : s.disks) d.mass_kg = 1e-5;
  s.thickness_mm = 10;
}

// A run directory as `rootdem simulate` leaves it: snapshots/ with one file per output time.
void make_run(const fs::path& run, double box_width_mm = 30, bool contacts = false) {
  SyntheticBedDef def;
  def.soil_disks = 400;
  def.box_width_mm = box_width_mm;
  def.box_height_mm = 30;
  const double times_s[] = {0.0, 0.05, 0.1};
  for (int i = 0; i < 3; ++i) {
    def.root_elements = 5 + 5 * static_cast<std::size_t>(i);
    Snapshot s = synthetic_bed(def);
    s.t_sim_s = times_s[i];
    s.t_exp_h = times_s[i] * 905;
    if (contacts) add_chain_contacts(s);
    fs::path file = run / "snapshots" / ("snap_" + std::to_string(i));
    file += ".snap";
    save_snapshot(s, file);
  }
}

bool has_png(const fs::path& dir) {
  if (!fs::exists(dir)) return false;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") return true;
  return false;
}

TEST(RenderCommand, RerendersSavedSnapshots) {
  TempDir tmp("cmd_render");
  make_run(tmp.path() / "run");
  const fs::path out = tmp.path() / "out";
  const Result r = run_shell("render " + quoted(tmp.path() / "run") + " --out " + quoted(out) +
                             " --scale-px-per-mm 4 --view both --scale-bar --frame --movie");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"t0.0000s_0.0h_photo.png", "t0.0500s_45.2h_mask.png", "t0.1000s_90.5h_photo.png",
                           "t0.1000s_90.5h_mask.png", "growth.mp4", "render.json"})
    EXPECT_TRUE(fs::exists(out / name)) << name << "\n" << r.output;
  const cv::Mat photo = cv::imread((out / "t0.1000s_90.5h_photo.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(photo.size(), cv::Size(120, 120));
  std::ifstream in(out / "render.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("frames").size(), 3u);
  EXPECT_GT(j.at("render_ms_per_frame").get<double>(), 0);
  EXPECT_EQ(j.at("width_px").get<int>(), 120);
}

TEST(RenderCommand, MaskOnly) {
  TempDir tmp("cmd_render_mask");
  make_run(tmp.path() / "run");
  const Result r = run_shell("render " + quoted(tmp.path() / "run") + " --out " + quoted(tmp.path() / "out") +
                             " --view mask --scale-px-per-mm 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(tmp.path() / "out" / "t0.0500s_45.2h_mask.png"));
  EXPECT_FALSE(fs::exists(tmp.path() / "out" / "t0.0500s_45.2h_photo.png"));
}

void expect_one_line_error(const Result& r, const std::string& needle) {
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rootdem: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

TEST(RenderCommand, ForceViewFramesWithOneScaleForTheRun) {
  TempDir tmp("cmd_render_forces");
  make_run(tmp.path() / "run", 30, true);
  const fs::path out = tmp.path() / "out";
  const Result r = run_shell("render " + quoted(tmp.path() / "run") + " --out " + quoted(out) +
                             " --view forces --scale-px-per-mm 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"t0.0000s_0.0h_forces.png", "t0.1000s_90.5h_forces.png"})
    EXPECT_TRUE(fs::exists(out / name)) << name << "\n" << r.output;
  EXPECT_FALSE(fs::exists(out / "t0.1000s_90.5h_photo.png"));
  std::ifstream in(out / "render.json");
  const auto j = nlohmann::json::parse(in);
  // Forces 0 … 0.099 N in equal shares: the 99th percentile 0.099 N, rounded up to 0.1 N.
  EXPECT_NEAR(j.at("forces").at("force_scale_N").get<double>(), 0.1, 1e-12);
  EXPECT_EQ(j.at("frames").at(0).at("forces").get<std::string>(), "t0.0000s_0.0h_forces.png");
  const Result fixed = run_shell("render " + quoted(tmp.path() / "run") + " --out " + quoted(tmp.path() / "out2") +
                                 " --view forces --scale-px-per-mm 1 --force-scale-N 0.5 --colour-map cividis");
  ASSERT_EQ(fixed.exit_code, 0) << fixed.output;
  std::ifstream in2(tmp.path() / "out2" / "render.json");
  EXPECT_EQ(nlohmann::json::parse(in2).at("forces").at("force_scale_N").get<double>(), 0.5);
  const std::string base = "render " + quoted(tmp.path() / "run") + " --out " + quoted(tmp.path() / "bad") + " --view forces";
  expect_one_line_error(run_shell(base + " --force-scale-N -1"), "allowed (0, 1e+06] N");
  expect_one_line_error(run_shell(base + " --colour-map jet"), "allowed viridis or cividis");
  EXPECT_FALSE(has_png(tmp.path() / "bad"));
}

TEST(RenderCommand, ForceViewOfVersion1SnapshotsIsAClearError) {
  TempDir tmp("cmd_render_v1");
  fs::create_directories(tmp.path() / "run" / "snapshots");
  fs::copy_file(fs::path(ROOTDEM_SOURCE_DIR) / "tests/render/data/snapshot_v1.snap",
                tmp.path() / "run" / "snapshots" / "old.snap");
  const std::string base = "render " + quoted(tmp.path() / "run") + " --out " + quoted(tmp.path() / "out");
  expect_one_line_error(run_shell(base + " --view forces"), "has no contact forces");
  EXPECT_FALSE(has_png(tmp.path() / "out"));
  const Result photo = run_shell(base + " --view photo --scale-px-per-mm 4");
  EXPECT_EQ(photo.exit_code, 0) << photo.output << " (old snapshots still render as photos)";
}

// The command's path to sim/export_run.hpp (whose choices and errors tests/formats covers).
TEST(ExportCommand, WritesTheFormatAskedFor) {
  TempDir tmp("cmd_export");
  make_run(tmp.path() / "run", 30, true);
  const std::string run = "export " + quoted(tmp.path() / "run");
  const Result vtp = run_shell(run + " --format vtp --time 0.05 --out " + quoted(tmp.path() / "vtp"));
  ASSERT_EQ(vtp.exit_code, 0) << vtp.output;
  EXPECT_TRUE(fs::exists(tmp.path() / "vtp" / "t0.0500s_45.2h.vtp")) << vtp.output;
  EXPECT_TRUE(fs::exists(tmp.path() / "vtp" / "run.pvd")) << vtp.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "vtp" / "t0.0000s_0.0h.vtp"));
  expect_one_line_error(run_shell(run + " --format xyz --out " + quoted(tmp.path() / "x")),
                        "allowed vtp, lammps-data or csv");
  EXPECT_FALSE(fs::exists(tmp.path() / "x"));
}

TEST(RenderCommand, MissingRunDirIsAClearError) {
  TempDir tmp("cmd_render_bad");
  const Result r = run_shell("render " + quoted(tmp.path() / "nope") + " --out " + quoted(tmp.path() / "out"));
  expect_one_line_error(r, "no snapshots/ folder");
  EXPECT_FALSE(has_png(tmp.path() / "out"));
}

TEST(RenderCommand, EmptySnapshotsFolderIsAClearError) {
  TempDir tmp("cmd_render_empty");
  fs::create_directories(tmp.path() / "run" / "snapshots");
  const Result r = run_shell("render " + quoted(tmp.path() / "run") + " --out " + quoted(tmp.path() / "out"));
  expect_one_line_error(r, "no .snap files");
}

TEST(RenderCommand, CorruptSnapshotIsAClearError) {
  TempDir tmp("cmd_render_corrupt");
  make_run(tmp.path() / "run");
  std::ofstream(tmp.path() / "run" / "snapshots" / "snap_1.snap", std::ios::trunc) << "garbage";
  const Result r = run_shell("render " + quoted(tmp.path() / "run") + " --out " + quoted(tmp.path() / "out"));
  expect_one_line_error(r, "snap_1.snap");
  EXPECT_FALSE(has_png(tmp.path() / "out"));
}

TEST(RenderCommand, BadScalesAreRefusedBeforeWriting) {
  TempDir tmp("cmd_render_scale");
  make_run(tmp.path() / "run");
  const std::string base = "render " + quoted(tmp.path() / "run") + " --out " + quoted(tmp.path() / "out");
  // Every out-of-range value is covered by ImageGeometry tests; here the command's path to them.
  expect_one_line_error(run_shell(base + " --scale-px-per-mm 0"), "allowed 0.5-50 px/mm");
  expect_one_line_error(run_shell(base + " --scale-px-per-mm 60"), "allowed 0.5-50 px/mm");
  expect_one_line_error(run_shell(base + " --view sideways"), "allowed photo, mask, both or forces");
  EXPECT_FALSE(has_png(tmp.path() / "out"));
}

TEST(RenderCommand, ImageTooLargeForTheBoxIsRefusedBeforeWriting) {
  TempDir tmp("cmd_render_big");
  make_run(tmp.path() / "run", 400);  // 400 mm at 45 px/mm: 18000 px wide
  const Result r = run_shell("render " + quoted(tmp.path() / "run") + " --out " + quoted(tmp.path() / "out") +
                             " --scale-px-per-mm 45");
  expect_one_line_error(r, "16384 px a side");
  EXPECT_FALSE(has_png(tmp.path() / "out"));
}

}  // namespace
}  // namespace rootdem::render

namespace rootdem::render {
namespace {

TEST(BenchRenderCommand, SmokeRunWritesJson) {
  TempDir tmp("bench_render");
  const fs::path json = tmp.path() / "bench.json";
  const Result r = run_shell("bench-render --frames 3 --warmup-frames 1 --encode-frames 1 --scale-px-per-mm 1 --out " +
                             quoted(json));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("soil_disks").get<int>(), 28258);
  EXPECT_EQ(j.at("width_px").get<int>(), 200);
  EXPECT_EQ(j.at("height_px").get<int>(), 250);
  EXPECT_GT(j.at("photo_ms").at("median").get<double>(), 0);
  EXPECT_EQ(j.at("rss_series_mb").size(), 2u);
  expect_one_line_error(run_shell("bench-render --frames 0"), "allowed 1-100000");
}

}  // namespace
}  // namespace rootdem::render
