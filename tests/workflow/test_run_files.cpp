// One reader and one writer per run file: timeseries.csv and sweep.csv read back by column name,
// study sweep files written through toml++ and read by the sweep planner, summary.json's status.
#include <fstream>
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "tests/support/small_worlds.hpp"
#include "workflow/run_files.hpp"
#include "workflow/run_summary.hpp"
#include "workflow/sweep_plan.hpp"
#include "workflow/sweep_table.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;
using test::TempDir;
using test::write_bytes;

TEST(Timeseries, ReadByColumnNameWhateverTheOrder) {
  TempDir dir("timeseries");
  write_bytes(dir / "t.csv", "cap_reaction_N,extra,tip_depth_mm,t_sim_s,root_length_mm,t_exp_h\n"
                             "0.5,9,2.0,0.01,11,0.1\n"
                             "0.75,9,,0.02,12,0.2\n"
                             "1,2\n");  // a short (torn) row is skipped
  const auto rows = read_timeseries(dir / "t.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].t_sim_s, 0.01);
  EXPECT_DOUBLE_EQ(rows[0].tip_depth_mm, 2.0);
  EXPECT_DOUBLE_EQ(rows[0].cap_reaction_N, 0.5);
  EXPECT_DOUBLE_EQ(rows[1].root_length_mm, 12);
  EXPECT_DOUBLE_EQ(rows[1].tip_depth_mm, 0.0);  // an empty cell reads as 0
  EXPECT_DOUBLE_EQ(rows[1].t_exp_h, 0.2);
}

TEST(Timeseries, AMissingColumnIsRefused) {
  TempDir dir("timeseries_bad");
  write_bytes(dir / "t.csv", "t_sim_s,t_exp_h,root_length_mm,tip_depth_mm\n0,0,1,1\n");
  EXPECT_THROW(read_timeseries(dir / "t.csv"), InputError);
  EXPECT_TRUE(read_timeseries(dir / "absent.csv").empty());
}

TEST(SweepTable, CellsByColumnNameWithQuotedCommasAndQuotes) {
  TempDir dir("sweep_table");
  write_bytes(dir / "sweep.csv", "id,seed,\"a,b\",status,message\n"
                                 "s1-1,1,0.5,ok,\n"
                                 "s2-1,2,0.6,failed,\"blew up, \"\"energy\"\" rose\"\n");
  const SweepTable t = read_sweep_table(dir / "sweep.csv");
  ASSERT_EQ(t.columns, (std::vector<std::string>{"id", "seed", "a,b", "status", "message"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].at("id"), "s1-1");
  EXPECT_EQ(t.rows[0].at("a,b"), "0.5");
  EXPECT_EQ(t.rows[0].at("message"), "");
  EXPECT_EQ(t.rows[1].at("status"), "failed");
  EXPECT_EQ(t.rows[1].at("message"), "blew up, \"energy\" rose");
}

TEST(SweepTable, ARowWiderThanTheHeaderIsRefused) {
  TempDir dir("sweep_table_bad");
  write_bytes(dir / "sweep.csv", "id,status\ns1,ok,extra\n");
  EXPECT_THROW(read_sweep_table(dir / "sweep.csv"), InputError);
  EXPECT_THROW(read_sweep_table(dir / "absent.csv"), InputError);
}

TEST(SweepFile, WrittenThroughTomlAndReadBackByThePlanner) {
  TempDir dir("sweep_file");
  SweepFile f;
  f.comment = "a study point \"x\"";
  f.name = "point \"x\"";
  f.scene = test::tiny_scene_path();  // the planner loads it with the overrides
  f.seeds = 3;
  f.overrides = {{"growth.duration_s", "0.03"}, {"output.times_s", "[0.0, 0.03]"}, {"sleeping.enabled", "false"}};
  write_sweep_file(dir / "sweep.toml", f);
  const SweepPlan plan = load_sweep(dir / "sweep.toml");
  EXPECT_EQ(plan.name, "point \"x\"");
  ASSERT_EQ(plan.runs.size(), 3u);
  EXPECT_EQ(plan.runs[2].seed, 3u);
  ASSERT_EQ(plan.overrides.size(), 3u);
  EXPECT_EQ(plan.overrides[0].key, "growth.duration_s");
  EXPECT_EQ(std::stod(plan.overrides[0].value), 0.03);
  EXPECT_EQ(plan.overrides[2].value, "false");
}

TEST(SweepFile, AValueThatIsNotTomlIsRefused) {
  TempDir dir("sweep_file_bad");
  SweepFile f;
  f.name = "bad";
  f.scene = dir / "scene.toml";
  f.overrides = {{"growth.duration_s", "0.03 s"}};
  EXPECT_THROW(write_sweep_file(dir / "sweep.toml", f), InputError);
  EXPECT_FALSE(fs::exists(dir / "sweep.toml"));
}

TEST(RunSummary, OkAndStalledAreFinishedAndNothingElse) {
  EXPECT_TRUE(is_finished("ok"));
  EXPECT_TRUE(is_finished("stalled"));
  for (const char* other : {"failed", "", "OK", "pending", "running"}) EXPECT_FALSE(is_finished(other)) << other;
}

TEST(RunSummary, MissingOrTornSummaryIsNotARunState) {
  TempDir dir("summary");
  EXPECT_FALSE(read_summary(dir.path()).has_value());
  EXPECT_EQ(run_state(dir.path()), RunState::Pending);
  write_bytes(dir / "summary.json", "{\"status\": \"ok\"");  // torn
  EXPECT_FALSE(read_summary(dir.path()).has_value());
  EXPECT_EQ(run_state(dir.path()), RunState::Pending);
  write_bytes(dir / "summary.json", "{\"status\": \"stalled\"}");
  EXPECT_EQ(run_state(dir.path()), RunState::Done);
  write_bytes(dir / "summary.json", "{\"status\": \"failed\", \"message\": \"why\"}");
  std::string message;
  EXPECT_EQ(run_state(dir.path(), &message), RunState::Failed);
  EXPECT_EQ(message, "why");
}

}  // namespace rootdem::workflow
