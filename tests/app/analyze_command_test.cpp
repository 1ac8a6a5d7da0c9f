// `rootdem analyze` end to end: generated images in, outputs and exit status out, and one-line
// errors for bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include "common/json.hpp"
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "tests/support/rootdem_command.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
};

int lines_in(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

class AnalyzeCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rootdem-analyze-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Outcome rootdem(const std::vector<std::string>& args) {
    const rootdem::test::SeparateOutputs r = rootdem::test::run_rootdem_separately(args);
    return {r.exit_code, r.out, r.err};
  }

  std::string line_mask(const std::string& name) {
    cv::Mat m = cv::Mat::zeros(400, 600, CV_8UC1);
    cv::line(m, {20, 200}, {580, 200}, 255);
    const fs::path p = dir_ / name;
    cv::imwrite(p.string(), m);
    return p.string();
  }

  std::string root_photo(const std::string& name) {
    cv::Mat photo(900, 700, CV_8UC3, cv::Scalar(205, 70, 50));
    cv::Mat grain(photo.size(), CV_8UC3);
    cv::randn(grain, cv::Scalar::all(0), cv::Scalar::all(3));
    photo += grain;
    cv::line(photo, {350, 40}, {370, 860}, cv::Scalar(225, 228, 232), 5, cv::LINE_AA);
    for (int y = 120; y < 760; y += 90) {
      cv::line(photo, {355 + (y - 40) / 40, y}, {200, y + 120}, cv::Scalar(225, 228, 232), 2, cv::LINE_AA);
      cv::line(photo, {355 + (y - 40) / 40, y + 40}, {520, y + 150}, cv::Scalar(225, 228, 232), 2, cv::LINE_AA);
    }
    const fs::path p = dir_ / name;
    cv::imwrite(p.string(), photo);
    return p.string();
  }

  void expect_one_line_error(const Outcome& r, const std::string& names, const std::string& what) {
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(lines_in(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("rootdem: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  }

  fs::path dir_;
};

TEST_F(AnalyzeCommand, MaskInputWritesJsonOverlayAndSummary) {
  const std::string mask = line_mask("line.png");
  const Outcome r = rootdem({"analyze", mask, "--input", "mask", "--out", (dir_ / "out").string(), "--no-plot"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("line.png: D = 1.0000"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(rootdem::test::read_bytes(dir_ / "out" / "line.json"));
  EXPECT_NEAR(j["fractal_dimension"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(j["fractal_dimension_ci95"].size(), 2u);
  EXPECT_EQ(j["box_sizes_px"].size(), j["box_counts"].size());
  EXPECT_NEAR(j["skeleton_length_px"].get<double>(), 560.0, 1.0);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_TRUE(fs::exists(dir_ / "out" / "line_overlay.png"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "line_loglog.png"));
  EXPECT_EQ(lines_in(rootdem::test::read_bytes(dir_ / "out" / "summary.csv")), 2);
}

TEST_F(AnalyzeCommand, PhotoWithScaleAndLogLogPlot) {
  const std::string photo = root_photo("seedling.jpg");
  const Outcome r = rootdem({"analyze", photo, "--out", (dir_ / "out").string(), "--px-per-mm", "12.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(rootdem::test::read_bytes(dir_ / "out" / "seedling.json"));
  EXPECT_EQ(j["px_per_mm_source"], "option");
  EXPECT_NEAR(j["length_mm"].get<double>(), j["length_px"].get<double>() / 12.5, 1e-9);
  EXPECT_EQ(j["segmentation"]["polarity"], "light");
  EXPECT_GT(fs::file_size(dir_ / "out" / "seedling_loglog.png"), 1000u);
  const cv::Mat overlay = cv::imread((dir_ / "out" / "seedling_overlay.png").string());
  EXPECT_EQ(overlay.size(), cv::Size(700, 900));
}

TEST_F(AnalyzeCommand, NonImageFileIsAOneLineError) {
  const fs::path bad = dir_ / "notes.jpg";
  std::ofstream(bad) << "not an image\n";
  const Outcome r = rootdem({"analyze", bad.string(), "--out", (dir_ / "out").string(), "--no-plot"});
  expect_one_line_error(r, bad.string(), "allowed");
  EXPECT_FALSE(fs::exists(dir_ / "out" / "notes.json"));
}

TEST_F(AnalyzeCommand, MissingTruncatedAndHugeFiles) {
  expect_one_line_error(rootdem({"analyze", (dir_ / "nope.png").string(), "--out", (dir_ / "out").string()}),
                        "nope.png", "file not found");
  std::vector<unsigned char> jpg;
  cv::imencode(".jpg", cv::Mat(300, 300, CV_8UC3, cv::Scalar(10, 200, 30)), jpg);
  std::ofstream(dir_ / "cut.jpg", std::ios::binary).write(reinterpret_cast<const char*>(jpg.data()), static_cast<std::streamsize>(jpg.size() / 2));
  expect_one_line_error(rootdem({"analyze", (dir_ / "cut.jpg").string(), "--out", (dir_ / "out").string()}),
                        "cut.jpg", "truncated jpeg");
  // A PNG header claiming 20000 x 10000 px; nothing is decoded.
  const unsigned char png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                               0, 0, 0x4E, 0x20, 0, 0, 0x27, 0x10, 8, 0, 0, 0, 0, 0, 0, 0, 0,
                               0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  std::ofstream(dir_ / "huge.png", std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
  expect_one_line_error(rootdem({"analyze", (dir_ / "huge.png").string(), "--out", (dir_ / "out").string()}),
                        "huge.png", "allowed at most 100.0 MP");
}

TEST_F(AnalyzeCommand, BadOptionsAreOneLineErrors) {
  const std::string mask = line_mask("m.png");
  const std::string out = (dir_ / "out").string();
  expect_one_line_error(rootdem({"analyze", mask, "--out", out, "--roi", "1,2,3"}), "--roi", "allowed x,y,w,h");
  expect_one_line_error(rootdem({"analyze", mask, "--out", out, "--roi", "500,0,200,200"}), "--roi", "not inside");
  expect_one_line_error(rootdem({"analyze", mask, "--out", out, "--px-per-mm", "0"}), "--px-per-mm", "allowed a number > 0");
  expect_one_line_error(rootdem({"analyze", mask, "--out", out, "--skeletonize"}), "--skeletonize", "allowed only with --input mask");
  expect_one_line_error(rootdem({"analyze", mask, "--out", out, "--trace", (dir_ / "other.rsml").string(), "--trace",
                                 (dir_ / "more.rsml").string()}),
                        "other.rsml", "matches no image stem");
  const Outcome r = rootdem({"analyze", mask, "--out", out, "--polarity", "sideways"});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--polarity"), std::string::npos) << r.err;
}

TEST_F(AnalyzeCommand, BatchReportsEachFailureAndKeepsTheRest) {
  const std::string good = line_mask("good.png");
  const fs::path bad = dir_ / "bad.png";
  std::ofstream(bad) << "garbage";
  const Outcome r = rootdem({"analyze", good, bad.string(), "--input", "mask", "--out", (dir_ / "out").string(), "--no-plot"});
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines_in(r.err), 2) << r.err;  // the bad file, then the count
  EXPECT_NE(r.err.find("1 of 2 images could not be analysed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "good.json"));
  const std::string csv = rootdem::test::read_bytes(dir_ / "out" / "summary.csv");
  EXPECT_EQ(lines_in(csv), 3);
  EXPECT_NE(csv.find("error: "), std::string::npos);
}

TEST_F(AnalyzeCommand, EmptyMaskGivesAStatusNotACrash) {
  const fs::path p = dir_ / "empty.png";
  cv::imwrite(p.string(), cv::Mat::zeros(64, 64, CV_8UC1));
  const Outcome r = rootdem({"analyze", p.string(), "--input", "mask", "--out", (dir_ / "out").string(), "--no-plot"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(rootdem::test::read_bytes(dir_ / "out" / "empty.json"));
  EXPECT_TRUE(j["fractal_dimension"].is_null());
  EXPECT_NE(j["status"].get<std::string>().find("unreliable"), std::string::npos);
}

}  // namespace
