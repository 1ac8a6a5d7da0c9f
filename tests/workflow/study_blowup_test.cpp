// The blow-up detector of the stability study: a dropped bed run past the critical step trips the
// runtime guard, one well below it does not, and the bisection brackets the edge.
#include <gtest/gtest.h>

#include "workflow/blowup_probe.hpp"
#include "sim/species.hpp"
#include "sim/stability.hpp"

namespace rootdem::workflow {

namespace {

// The paper's laws and three sizes, 200 disks in a 20 mm box, no root.
SceneDef small_bed() {
  SceneDef s = default_scene();
  s.root.enabled = false;
  s.sleep.enabled = false;
  s.soil.count = 200;
  s.box.width_m = 0.020;
  s.box.generation_height_m = 0.050;
  s.box.height_m = s.box.generation_height_m;
  s.numerics.allow_unstable = true;
  s.numerics.threads = 1;
  return s;
}

double predicted(const SceneDef& s) { return predict_stability(s, build_species_table(s)).critical_dt_s; }

}  // namespace

TEST(BlowupProbe, BelowTheCriticalStepTheGuardStaysSilent) {
  SceneDef s = small_bed();
  s.numerics.dt_s = 0.5 * predicted(s);
  const DropResult r = probe_drop(s, 0.08);
  EXPECT_FALSE(r.tripped) << r.message;
  EXPECT_GT(r.steps, 1000u);
}

TEST(BlowupProbe, PastTheCriticalStepTheGuardTrips) {
  SceneDef s = small_bed();
  s.numerics.dt_s = 2.5 * predicted(s);
  const DropResult r = probe_drop(s, 0.08);
  EXPECT_TRUE(r.tripped);
  EXPECT_NE(r.message.find("step "), std::string::npos) << r.message;
}

TEST(BlowupProbe, BisectionBracketsTheEdge) {
  SceneDef s = small_bed();
  const double p = predicted(s);
  const BlowupSearch b = find_blowup_dt(s, {0.5 * p, p, 1.5 * p, 2.5 * p}, 0.06, 0.1);
  ASSERT_GT(b.blowup_dt_s, 0.0);
  ASSERT_GT(b.stable_dt_s, 0.0);
  EXPECT_LT(b.stable_dt_s, b.blowup_dt_s);
  EXPECT_LE(b.blowup_dt_s / b.stable_dt_s, 1.1 + 1e-12);
  // Pair-critical damping on leapfrog: the prediction is a safe bound within a small factor.
  EXPECT_GT(b.blowup_dt_s, 0.8 * p);
  EXPECT_LT(b.blowup_dt_s, 2.5 * p);
  for (const auto& sample : b.samples) EXPECT_EQ(sample.tripped, sample.dt_s >= b.blowup_dt_s) << sample.dt_s;
}

}  // namespace rootdem::workflow
