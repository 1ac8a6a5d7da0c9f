// `rootdem study`: bad input gets one line and a non-zero exit, before anything is written.
#include <gtest/gtest.h>

#include "tests/support/rootdem_command.hpp"

namespace rootdem::test {

TEST(StudyCommand, UnknownStudyIsOneLineError) {
  const auto dir = temp_dir("study_unknown");
  const CommandResult r = run_rootdem({"study", "stabilty", "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown study 'stabilty'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stability, speed-accuracy or flexibility"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(StudyCommand, OutIsRequired) {
  const CommandResult r = run_rootdem({"study", "stability"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
}

}  // namespace rootdem::test
