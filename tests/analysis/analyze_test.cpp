// The whole measurement of one image, its JSON, summary CSV and overlay.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "analysis/analyze.hpp"
#include "analysis/measurement_json.hpp"
#include "analysis/overlay.hpp"
#include "analysis/summary_csv.hpp"
#include "common/error.hpp"
#include "analysis/exact_fractals.hpp"
#include "tests/analysis/synthetic_photo.hpp"
#include "tests/support/temp_dir.hpp"

namespace rootdem::analysis {
namespace {

using test::TempDir;

AnalysisOptions mask_input(bool skeletonize = false) {
  AnalysisOptions o;
  o.input = InputKind::mask;
  o.skeletonize = skeletonize;
  return o;
}

// No NaN or infinity may reach an output file.
void expect_clean_json(const nlohmann::json& j) {
  const std::string text = j.dump();
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
  for (const char* key : {"fractal_dimension", "fractal_dimension_ci95", "r_squared", "box_sizes_px", "box_counts",
                          "skeleton_length_px", "status"})
    EXPECT_TRUE(j.contains(key)) << key;
}

TEST(Analyze, MaskOfAFilledSquareIsTwoAndSkipsTheSkeleton) {
  const Analysis a = analyze_pixels(testing::filled_square(512, 400, 56), mask_input());
  EXPECT_EQ(a.measurement.box_counted, "mask");
  EXPECT_NEAR(a.measurement.box.fractal_dimension, 2.0, 1e-9);
  EXPECT_EQ(a.measurement.status, "ok");
  ASSERT_EQ(a.measurement.warnings.size(), 1u);
  EXPECT_NE(a.measurement.warnings[0].find("skeleton not computed"), std::string::npos);
  expect_clean_json(measurement_to_json(a.measurement));
}

TEST(Analyze, MaskOfALineIsOneAndItsLengthIsMeasured) {
  cv::Mat m = cv::Mat::zeros(600, 600, CV_8UC1);
  cv::line(m, {20, 300}, {580, 300}, 255);
  const Analysis a = analyze_pixels(m, mask_input());
  EXPECT_NEAR(a.measurement.box.fractal_dimension, 1.0, 1e-9);
  EXPECT_NEAR(a.measurement.skeleton.length_px, 560, 1.0);
  EXPECT_EQ(a.measurement.skeleton.tips, 2);
}

TEST(Analyze, SkeletonizeThinsARenderedRootMask) {
  cv::Mat m = cv::Mat::zeros(800, 800, CV_8UC1);
  cv::line(m, {400, 20}, {420, 780}, 255, 9);
  const Analysis thick = analyze_pixels(m, mask_input(false));
  const Analysis thin = analyze_pixels(m, mask_input(true));
  EXPECT_EQ(thin.measurement.box_counted, "skeleton");
  EXPECT_NEAR(thin.measurement.box.fractal_dimension, 1.0, 0.02);
  EXPECT_GT(thick.measurement.box.foreground_px, 8 * thin.measurement.box.foreground_px);
}

TEST(Analyze, DarkPolarityInvertsMasks) {
  cv::Mat m(300, 300, CV_8UC1, cv::Scalar(255));
  cv::line(m, {10, 150}, {290, 150}, 0);
  AnalysisOptions o = mask_input();
  o.segmentation.polarity = Polarity::dark;
  EXPECT_NEAR(analyze_pixels(m, o).measurement.box.fractal_dimension, 1.0, 1e-9);
}

TEST(Analyze, EmptyMaskIsUnreliableNotAnError) {
  const Analysis a = analyze_pixels(cv::Mat::zeros(64, 64, CV_8UC1), mask_input());
  EXPECT_NE(a.measurement.status.find("unreliable"), std::string::npos);
  EXPECT_FALSE(a.measurement.box.has_estimate);
  const nlohmann::json j = measurement_to_json(a.measurement);
  expect_clean_json(j);
  EXPECT_TRUE(j["fractal_dimension"].is_null());
}

TEST(Analyze, OneAndEightPixelImages) {
  for (int n : {1, 8}) {
    for (InputKind k : {InputKind::photo, InputKind::mask}) {
      AnalysisOptions o;
      o.input = k;
      const Analysis a = analyze_pixels(cv::Mat(n, n, CV_8UC1, cv::Scalar(200)), o);
      EXPECT_EQ(a.measurement.status.rfind("unreliable: ", 0), 0u) << a.measurement.status;
      expect_clean_json(measurement_to_json(a.measurement));
    }
  }
}

TEST(Analyze, AllWhiteMaskWithSkeletonizeIsRefused) {
  try {
    (void)analyze_pixels(cv::Mat(600, 600, CV_8UC1, cv::Scalar(255)), mask_input(true));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("allowed at most 256 px for --skeletonize"), std::string::npos) << e.what();
  }
}

TEST(Analyze, PhotoWithPixelsPerMillimetre) {
  const testing::SyntheticPhoto s =
      testing::synthetic_root_photo({800, 1100}, testing::Look::light_roots_on_blue_paper, 8);
  AnalysisOptions o;
  o.px_per_mm = 10.0;
  const Analysis a = analyze_pixels(s.photo, o);
  const Measurement& m = a.measurement;
  EXPECT_EQ(m.status, "ok");
  EXPECT_EQ(m.px_per_mm_source, "option");
  EXPECT_NEAR(m.length_px / s.length_px, 1.0, 0.08);
  const nlohmann::json j = measurement_to_json(m);
  expect_clean_json(j);
  EXPECT_NEAR(j["length_mm"].get<double>(), m.length_px / 10.0, 1e-9);
  EXPECT_EQ(j["units"], "px and mm");
  ASSERT_TRUE(j.contains("segmentation"));
  EXPECT_EQ(j["segmentation"]["polarity"], "light");
}

TEST(Analyze, WithoutAScaleResultsStayInPixels) {
  const Analysis a = analyze_pixels(testing::circle_outline(300), mask_input());
  const nlohmann::json j = measurement_to_json(a.measurement);
  EXPECT_TRUE(j["px_per_mm"].is_null());
  EXPECT_TRUE(j["length_mm"].is_null());
  EXPECT_NE(j["units"].get<std::string>().find("px only"), std::string::npos);
}

TEST(Analyze, RegionOfInterest) {
  cv::Mat m = cv::Mat::zeros(400, 400, CV_8UC1);
  cv::line(m, {10, 100}, {390, 100}, 255);
  cv::line(m, {10, 300}, {390, 300}, 255);
  AnalysisOptions o = mask_input();
  o.roi = cv::Rect(0, 200, 400, 200);
  const Analysis a = analyze_pixels(m, o);
  EXPECT_NEAR(a.measurement.skeleton.length_px, 380, 1.0);
  EXPECT_EQ(a.images.origin, cv::Point(0, 200));
  o.roi = cv::Rect(300, 300, 200, 200);
  try {
    (void)analyze_pixels(m, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--roi 300,300,200,200 is not inside the 400 x 400 px image"), std::string::npos);
  }
}

TEST(Analyze, BadOptionsAreInputErrors) {
  AnalysisOptions o;
  o.px_per_mm = -1;
  EXPECT_THROW(validate_options(o), InputError);
  o = {};
  o.px_per_mm = std::nan("");
  EXPECT_THROW(validate_options(o), InputError);
  o = {};
  o.segmentation.high_threshold_sigma = 1;  // below the low threshold
  EXPECT_THROW(validate_options(o), InputError);
  o = {};
  o.box.fit.fixed_min_px = 50;
  o.box.fit.fixed_max_px = 10;
  EXPECT_THROW(validate_options(o), InputError);
}

TEST(Analyze, TraceComparisonOnASyntheticPhoto) {
  TempDir dir("analyze");
  const testing::SyntheticPhoto s =
      testing::synthetic_root_photo({900, 1200}, testing::Look::light_roots_on_blue_paper, 10);
  ASSERT_TRUE(cv::imwrite((dir / "plant.png").string(), s.photo));
  std::string rsml = "<rsml><metadata><unit>pixel</unit></metadata><scene><plant>";
  for (const auto& root : s.roots) {
    rsml += "<root><geometry><polyline>";
    for (const cv::Point2d& p : root) rsml += "<point x=\"" + std::to_string(p.x) + "\" y=\"" + std::to_string(p.y) + "\"/>";
    rsml += "</polyline></geometry></root>";
  }
  rsml += "</plant></scene></rsml>";
  test::write_bytes(dir / "plant.rsml", rsml);
  const Analysis a = analyze_image(dir / "plant.png", {}, dir / "plant.rsml");
  ASSERT_TRUE(a.measurement.trace);
  const TraceComparison& t = *a.measurement.trace;
  EXPECT_EQ(t.roots, static_cast<int>(s.roots.size()));
  EXPECT_NEAR(t.traced_length_px, s.length_px, 1e-6);
  EXPECT_NEAR(t.length_ratio, 1.0, 0.08);
  EXPECT_LE(std::abs(t.delta_dimension), 0.03);
  const nlohmann::json j = measurement_to_json(a.measurement);
  expect_clean_json(j);
  EXPECT_TRUE(j["trace"].contains("fractal_dimension"));

  write_overlay(dir / "plant_overlay.png", a);
  const cv::Mat overlay = cv::imread((dir / "plant_overlay.png").string());
  EXPECT_EQ(overlay.size(), s.photo.size());
  write_measurement_json(dir / "plant.json", a.measurement);
  EXPECT_EQ(nlohmann::json::parse(test::read_bytes(dir / "plant.json"))["status"], a.measurement.status);
}

TEST(SummaryCsv, OneRowPerImageAndErrorsInline) {
  const Analysis a = analyze_pixels(testing::circle_outline(400), mask_input());
  const std::string csv = summary_csv({{"circle.png", "", &a.measurement}, {"bad, file.png", "cannot read", nullptr}});
  std::vector<std::string> lines;
  std::stringstream in(csv);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  const auto commas = [](const std::string& l) {
    int n = 0, quoted = 0;
    for (char c : l) {
      quoted ^= c == '"';
      n += c == ',' && !quoted;
    }
    return n;
  };
  EXPECT_EQ(commas(lines[1]), commas(lines[0]));
  EXPECT_EQ(commas(lines[2]), commas(lines[0]));
  EXPECT_NE(lines[2].find("\"bad, file.png\""), std::string::npos);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace rootdem::analysis
