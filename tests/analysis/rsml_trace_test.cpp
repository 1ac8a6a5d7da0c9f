// Reading hand-traced RSML and rasterising it.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "analysis/rsml_trace.hpp"
#include "analysis/rsml_writer.hpp"
#include "common/error.hpp"
#include "tests/support/temp_dir.hpp"

namespace rootdem::analysis {
namespace {

using test::TempDir;
using test::write_bytes;

const char* kTrace = R"(<?xml version="1.0" encoding="UTF-8"?>
<rsml>
  <metadata><unit>pixel</unit><resolution>1</resolution></metadata>
  <scene>
    <plant ID="1">
      <root ID="1">
        <geometry><polyline>
          <point x="10" y="10"/><point x="10" y="110"/><point x="10.5" y="210"/>
        </polyline></geometry>
        <root ID="2">
          <geometry><polyline><point x="10" y="60"/><point x="70" y="140"/></polyline></geometry>
        </root>
      </root>
    </plant>
    <plant ID="2">
      <root ID="3"><geometry><polyline><point x="150" y="20"/><point x="150" y="50"/></polyline></geometry></root>
    </plant>
  </scene>
</rsml>
)";

TEST(Rsml, ReadsNestedRootsAndSumsLengths) {
  TempDir dir("rsml");
  write_bytes(dir / "t.rsml", kTrace);
  const RsmlTrace t = read_rsml(dir / "t.rsml");
  EXPECT_EQ(t.roots, 3);
  ASSERT_EQ(t.polylines.size(), 3u);
  EXPECT_NEAR(t.total_length_px, 100 + std::hypot(0.5, 100) + 100 + 30, 1e-9);
  EXPECT_DOUBLE_EQ(t.bounds.x, 10);
  EXPECT_DOUBLE_EQ(t.bounds.br().y, 210);
}

TEST(Rsml, RasterisesOnePixelLines) {
  TempDir dir("rsml");
  write_bytes(dir / "t.rsml", kTrace);
  const cv::Mat m = rasterise_trace(read_rsml(dir / "t.rsml"), {200, 250});
  EXPECT_EQ(m.size(), cv::Size(200, 250));
  EXPECT_EQ(m.at<unsigned char>(110, 10), 255);
  EXPECT_EQ(m.at<unsigned char>(35, 150), 255);
  EXPECT_EQ(m.at<unsigned char>(110, 12), 0);
  EXPECT_NEAR(cv::countNonZero(m), 100 + 100 + 80 + 30, 12);
}

void expect_error(const std::string& xml, const std::string& what) {
  TempDir dir("rsml");
  write_bytes(dir / "bad.rsml", xml);
  try {
    (void)read_rsml(dir / "bad.rsml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.rsml: "), std::string::npos) << e.what();
  }
}

TEST(Rsml, RefusesWhatItCannotMeasure) {
  expect_error("<rsml><scene><plant><root>", "not readable RSML");
  expect_error("<svg/>", "no <rsml> element");
  expect_error("<rsml><metadata><unit>cm</unit></metadata><scene/></rsml>", "coordinates in 'cm', allowed 'pixel'");
  expect_error("<rsml><metadata/></rsml>", "no <scene>");
  expect_error("<rsml><scene><plant/></scene></rsml>", "no root polylines");
  expect_error(R"(<rsml><scene><plant><root><geometry><polyline><point x="a" y="1"/></polyline></geometry></root></plant></scene></rsml>)",
               "is not numeric");
  TempDir dir("rsml");
  EXPECT_THROW(read_rsml(dir / "missing.rsml"), InputError);
}

}  // namespace
}  // namespace rootdem::analysis

// The one RSML writer: what it writes, the reader reads back (nesting, lengths, unit).
namespace rootdem::analysis {
namespace {

using test::TempDir;

TEST(RsmlWriter, NestedRootsReadBack) {
  RsmlDocument doc;
  doc.software = "rootdem test";
  doc.file_key = "written";
  RsmlRoot primary{"primary", kPrimaryRootTerm, {{10, 10}, {10, 110}}, {2.0, 1.5}, {}};
  RsmlRoot lateral{"lateral", kLateralRootTerm, {{10, 50}, {40, 90}}, {1.0, 1.0}, {}};
  lateral.children.push_back({"lateral", kLateralRootTerm, {{25, 70}, {25, 80}}, {}, {}});
  primary.children.push_back(lateral);
  doc.plants.push_back({"plant 1", {primary}});
  TempDir dir("rsml_writer");
  const auto path = dir.path() / "written.rsml";
  write_rsml(path, doc);
  const RsmlTrace t = read_rsml(path);
  EXPECT_EQ(t.roots, 3);
  ASSERT_EQ(t.depths.size(), 3u);
  EXPECT_EQ(t.depths[0], 0);
  EXPECT_EQ(t.depths[1], 1);
  EXPECT_EQ(t.depths[2], 2);
  EXPECT_NEAR(t.total_length_px, 100.0 + 50.0 + 10.0, 1e-9);
  EXPECT_NE(rsml_text(doc).find("<function name=\"diameter\" domain=\"polyline\">"), std::string::npos);
  // In mm the reader refuses it (traces must be in pixels): the unit is written as given.
  doc.unit = "mm";
  write_rsml(path, doc);
  EXPECT_THROW(read_rsml(path), InputError);
}

TEST(RsmlReader, RefusesAbsurdNesting) {
  std::string xml = "<rsml><scene><plant>";
  for (int i = 0; i < 80; ++i) xml += "<root><geometry><polyline><point x=\"1\" y=\"1\"/></polyline></geometry>";
  for (int i = 0; i < 80; ++i) xml += "</root>";
  xml += "</plant></scene></rsml>";
  TempDir dir("rsml_nesting");
  const auto path = dir.path() / "deep.rsml";
  test::write_bytes(path, xml);
  EXPECT_THROW(read_rsml(path), InputError);
}

}  // namespace
}  // namespace rootdem::analysis
