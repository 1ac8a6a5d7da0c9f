// The report page is written from whatever report.json holds. A report whose ensemble has no
// tortuosity statistic (a uniform-soil case has no interface to measure it at) once made the page
// read missing keys of a const JSON object: undefined behaviour that crashed `rootdem report` now
// and then. The page must show such parts as "–" instead.
#include <gtest/gtest.h>

#include "common/json.hpp"
#include "workflow/report_html.hpp"

namespace rootdem::workflow {
namespace {

using nlohmann::json;

json stat(double mean, int n) { return {{"mean", mean}, {"n", n}, {"ci95", nullptr}, {"sd", nullptr}}; }

// A quick one-seed uniform report with every check skipped, as `report --skip-check all` writes it.
json sparse_report() {
  json stats = {{"root_length_mm", stat(30.5, 1)}, {"tip_depth_mm", stat(25.0, 1)},
                {"tip_depth_at_0.20s_mm", stat(25.0, 1)}, {"cap_reaction_depth_slope_N_per_mm", stat(-0.001, 1)}};
  return {{"cases", "uniform"},
          {"seeds", 1},
          {"checks", json::array()},
          {"dimension_table", json::array({{{"what", "uniform soil, whole root"}, {"source", "simulation"},
                                            {"mean", 1.005}, {"n", 1}, {"ci95", nullptr}, {"paper", 1.0154}}})},
          {"ensembles", {{"uniform", {{"finished", 1}, {"runs", json::array()}, {"stats", stats}}}}}};
}

TEST(ReportHtml, PartsTheReportLeftOutReadAsDashes) {
  std::string page;
  ASSERT_NO_THROW(page = report_html(sparse_report()));
  EXPECT_NE(page.find("30.5 (n = 1)"), std::string::npos);
  EXPECT_NE(page.find("– / –"), std::string::npos) << "tortuosity top / bottom, absent in uniform soil";
  EXPECT_NE(page.find("1.0154"), std::string::npos);
}

TEST(ReportHtml, AnEmptyReportStillMakesAPage) {
  std::string page;
  ASSERT_NO_THROW(page = report_html(json::object()));
  EXPECT_NE(page.find("</html>"), std::string::npos);
}

// The guard that turned the crash into a test failure: reading a missing key of a const object
// throws in every build (common/json.hpp), where the library alone leaves it undefined under NDEBUG.
TEST(JsonGuard, MissingKeyOfAConstObjectThrows) {
  const json j = {{"present", 1}};
  EXPECT_EQ(j["present"].get<int>(), 1);
  EXPECT_THROW((void)j["absent"], std::logic_error);
}

}  // namespace
}  // namespace rootdem::workflow
