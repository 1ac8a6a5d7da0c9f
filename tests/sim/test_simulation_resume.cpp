// A run stopped at a checkpoint and resumed from it ends in the same state, bit for bit, with the
// same time series as a run that was never stopped.
#include <gtest/gtest.h>

#include "common/error.hpp"

#include "sim/simulation.hpp"
#include "tests/sim/bed_folder.hpp"
#include "tests/sim/sim_scenes.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

struct Killed {};

class KillAtCheckpoint : public SimulationObserver {
 public:
  KillAtCheckpoint(Simulation& sim, std::filesystem::path path, int at) : sim_(sim), path_(std::move(path)), at_(at) {}
  void on_checkpoint() override {
    sim_.save_checkpoint(path_);
    if (++seen_ == at_) throw Killed{};
  }

 private:
  Simulation& sim_;
  std::filesystem::path path_;
  int at_;
  int seen_ = 0;
};

SceneDef resume_scene() {
  return test::tiny_scene({"soil.count=600", "consolidation.duration_s=0.1", "root.n0_y_mm=22.0", "growth.duration_s=0.03",
                           "output.times_s=[0.0, 0.015, 0.03]", "box.generation_height_mm=70.0",
                           "output.checkpoint_every_s=0.01"});
}

}  // namespace

TEST(Resume, SameFinalStateAsAnUninterruptedRun) {
  test::BedFolder beds("resume");
  const SceneDef scene = resume_scene();
  SimulationObserver quiet;
  const auto whole = beds.prepared(scene);
  whole->grow(quiet);

  const auto killed = beds.prepared(scene);
  KillAtCheckpoint kill(*killed, beds.path() / "ck.rdck", 2);
  EXPECT_THROW(killed->grow(kill), Killed);

  Simulation resumed(scene);
  resumed.load_checkpoint(beds.path() / "ck.rdck");
  EXPECT_NEAR(resumed.growth_time_s(), 0.02, 1e-12) << "checkpoints at 0.01 s and 0.02 s; killed after the second";
  resumed.grow(quiet);
  EXPECT_EQ(test::state_hash(resumed.world()), test::state_hash(whole->world()));
  ASSERT_EQ(resumed.timeseries().size(), whole->timeseries().size());
  for (std::size_t k = 0; k < whole->timeseries().size(); ++k) {
    EXPECT_EQ(resumed.timeseries()[k].tip_depth_mm, whole->timeseries()[k].tip_depth_mm) << k;
    EXPECT_EQ(resumed.timeseries()[k].cap_reaction_N, whole->timeseries()[k].cap_reaction_N) << k;
  }
}

TEST(Resume, CheckpointOfAnotherSceneIsRefused) {
  test::BedFolder beds("resume-other");
  const SceneDef scene = resume_scene();
  beds.prepared(scene)->save_checkpoint(beds.path() / "ck.rdck");
  SceneDef other = scene;
  other.seed = 99;
  Simulation wrong(other);
  EXPECT_THROW(wrong.load_checkpoint(beds.path() / "ck.rdck"), InputError);
}

}  // namespace rootdem
