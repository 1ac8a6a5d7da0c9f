// The soil's neighbour list is rebuilt when a soil element has moved half a skin, and only then:
// the root's motion does not count, because root–soil contacts live in the root's own list, which
// checks the root's own displacement (RootModel::add_forces). What must hold throughout growth:
// whenever no rebuild is pending, every touching soil pair is in the list.
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <set>
#include <utility>

#include "sim/integrator.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/bed_folder.hpp"
#include "tests/sim/sim_scenes.hpp"

namespace rootdem {

namespace {

// Touching soil pairs (brute force over all pairs) that `list` does not hold.
std::size_t missing_touching_pairs(const World& w, const PairList& list) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  for (std::uint32_t i = 0; i + 1 < list.offset.size(); ++i)
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k) listed.insert({i, list.partner[k]});
  const auto& s = w.particles().state;
  const auto& r = w.particles().props.radius_m;
  std::size_t missing = 0;
  for (std::uint32_t i = 0; i < w.soil_count(); ++i)
    for (std::uint32_t j = i + 1; j < w.soil_count(); ++j)
      if (std::hypot(s.x[j] - s.x[i], s.y[j] - s.y[i]) < r[i] + r[j] && !listed.count({i, j})) ++missing;
  return missing;
}

// At every output of the growth phase: the list is checked unless a rebuild is pending.
class ListAudit : public SimulationObserver {
 public:
  explicit ListAudit(const Simulation*& sim) : sim_(sim) {}
  void on_output(const Snapshot&, std::size_t) override {
    const World& w = sim_->world();
    if (sim_->phase() != Phase::Growth) return;
    if (w.rebuild_pending()) {
      ++pending;
      return;
    }
    ++audited;
    missing += missing_touching_pairs(w, w.pairs());
    if (!control_done && audited == 1) {
      // Negative control: the audit sees one touching pair taken out of the list.
      PairList cut = w.pairs();
      for (std::uint32_t i = 0; i + 1 < cut.offset.size() && !control_done; ++i)
        for (std::uint32_t k = cut.offset[i]; k < cut.offset[i + 1]; ++k) {
          const auto& s = w.particles().state;
          const auto& r = w.particles().props.radius_m;
          const std::uint32_t j = cut.partner[k];
          if (std::hypot(s.x[j] - s.x[i], s.y[j] - s.y[i]) >= r[i] + r[j]) continue;
          cut.partner[k] = cut.partner[k] == 0 ? 1 : 0;  // now names another element
          control_missing = missing_touching_pairs(w, cut);
          control_done = true;
          break;
        }
    }
  }
  std::size_t audited = 0, pending = 0, missing = 0, control_missing = 0;
  bool control_done = false;

 private:
  const Simulation*& sim_;
};

}  // namespace

TEST(RebuildTrigger, RootMotionAloneDoesNotCount) {
  // Three elements; the last (index 2) is not tracked, as a root element is not.
  ParticleState s;
  s.resize(3);
  ParticleProps p;
  p.resize(3);
  for (std::size_t i = 0; i < 3; ++i) {
    p.inv_mass[i] = 1.0;
    s.vx[i] = i == 2 ? 10.0 : 0.1 * double(i + 1);
  }
  const std::vector<double> x0(3, 0.0), y0(3, 0.0);
  const ElementSet all{3, nullptr, 1};
  const double dt = 1e-3;
  ParticleState copy = s;
  // Tracked 0..1: the largest squared displacement is element 1's, (0.2 m/s × 1 ms)².
  EXPECT_NEAR(leapfrog_step(s, p, dt, {&x0, &y0, 2}, all), std::pow(0.2 * dt, 2), 1e-18);
  // Control: with every element tracked, element 2's 10 mm dominates.
  EXPECT_NEAR(leapfrog_step(copy, p, dt, {&x0, &y0, 3}, all), std::pow(10.0 * dt, 2), 1e-12);
  // The untracked element still moves.
  EXPECT_DOUBLE_EQ(s.x[2], 10.0 * dt);
}

TEST(RebuildTrigger, EveryTouchingSoilPairIsListedThroughoutGrowth) {
  test::BedFolder beds("rebuildtrigger");
  // The short growth run with an output every 0.25 ms of its 20 ms: 81 audits.
  SceneDef scene = test::short_growth_scene();
  scene.output.times_s.clear();
  for (int k = 0; k <= 80; ++k) scene.output.times_s.push_back(std::min(scene.growth.duration_s, 0.00025 * k));
  const auto sim = beds.prepared(scene);
  const Simulation* view = sim.get();
  ListAudit audit(view);
  const std::uint64_t rebuilds_before = sim->world().rebuilds();
  sim->grow(audit);
  EXPECT_GT(audit.audited, 60u) << audit.pending << " outputs had a rebuild pending";
  EXPECT_EQ(audit.missing, 0u);
  ASSERT_TRUE(audit.control_done);
  EXPECT_EQ(audit.control_missing, 1u);
  // The root moved (it grew), and the soil list was rebuilt during growth.
  EXPECT_GT(sim->root().chain().size(), 10u);
  EXPECT_GT(sim->world().rebuilds(), rebuilds_before);
}

}  // namespace rootdem
