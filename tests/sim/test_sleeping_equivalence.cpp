// Does sleeping soil change what we report? A paired equivalence test over 8 packings (CTest label
// "ensemble", Release build only): each packing grows the root twice from the same settled bed,
// sleeping on and off, and every reported quantity the simulator measures is compared pair by pair.
//
// Equivalence, per quantity, with SD the all-awake ensemble's standard deviation:
//   – means: the 90 % CI of the mean paired difference lies within ±¼·SD (two one-sided t-tests at
//     5 %);
//   – spread: the RMS of the paired differences is at most ½·SD, which bounds the change of the
//     ensemble's SD by ½·SD (|SD(a) − SD(b)| ≤ SD(a − b) ≤ RMS(a − b)).
// The shipped default must agree with the verdict (on only if equivalent), and an aggressive
// variant (50 mm/s, 2 mm wake radius) must fail it: the negative control.
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <string>
#include <vector>

#include "sim/scene_toml.hpp"
#include "sim/simulation.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {

namespace {

constexpr int kPackings = 8;
// Student t, 7 degrees of freedom, one-sided 95 %.
constexpr double kT95_7 = 1.894579;

using Quantities = std::map<std::string, double>;

Quantities grow(const SceneDef& scene, const std::filesystem::path& beds) {
  Simulation sim(scene);
  SimulationObserver quiet;
  sim.prepare_bed(beds, quiet);
  sim.grow(quiet);
  const World& w = sim.world();
  const auto& s = w.particles().state;
  const auto& chain = sim.root().chain();
  double path = 0, lateral = 0;
  for (std::size_t k = 1; k < chain.size(); ++k) path += std::hypot(s.x[chain[k]] - s.x[chain[k - 1]], s.y[chain[k]] - s.y[chain[k - 1]]);
  const double cx = s.x[chain.back()] - s.x[chain[0]], cy = s.y[chain.back()] - s.y[chain[0]];
  const double chord = std::hypot(cx, cy);
  for (auto i : chain)
    lateral = std::max(lateral, std::fabs((s.x[i] - s.x[chain[0]]) * cy - (s.y[i] - s.y[chain[0]]) * cx) / chord);
  const auto& rows = sim.timeseries();
  double reaction = 0, span = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double dt = rows[k].t_sim_s - rows[k - 1].t_sim_s;
    reaction += rows[k].cap_reaction_N * dt;
    span += dt;
  }
  return {{"tip_depth_mm", rows.back().tip_depth_mm},
          {"root_length_mm", rows.back().root_length_mm},
          {"tortuosity", path / chord},
          {"lateral_deviation_mm", lateral * 1e3},
          {"cap_reaction_mean_N", reaction / span},
          {"surface_heave_mm", rows.back().surface_heave_mm},
          {"stiffenings", double(rows.back().stiffenings)}};
}

struct Verdict {
  bool equivalent = true;
  std::string why;
};

Verdict compare(const std::vector<Quantities>& on, const std::vector<Quantities>& off) {
  Verdict v;
  for (const auto& [name, unused] : off.front()) {
    std::vector<double> d, ref;
    for (int k = 0; k < kPackings; ++k) {
      d.push_back(on[k].at(name) - off[k].at(name));
      ref.push_back(off[k].at(name));
    }
    auto mean = [](const std::vector<double>& x) {
      double m = 0;
      for (double a : x) m += a / double(x.size());
      return m;
    };
    auto sd = [&](const std::vector<double>& x) {
      const double m = mean(x);
      double s = 0;
      for (double a : x) s += (a - m) * (a - m);
      return std::sqrt(s / double(x.size() - 1));
    };
    const double sd_ref = sd(ref), md = mean(d), se = sd(d) / std::sqrt(double(kPackings));
    double rms = 0;
    for (double a : d) rms += a * a / double(kPackings);
    rms = std::sqrt(rms);
    // A quantity every packing agrees on (SD 0) is equivalent only if the pairs agree too.
    const double margin = std::max(0.25 * sd_ref, 1e-12);
    const bool means_ok = std::fabs(md) + kT95_7 * se <= margin;
    const bool spread_ok = rms <= std::max(0.5 * sd_ref, 1e-12);
    if (!means_ok || !spread_ok) {
      v.equivalent = false;
      v.why += name + " (mean diff " + std::to_string(md) + " ± " + std::to_string(kT95_7 * se) + ", margin " +
               std::to_string(margin) + "; rms diff " + std::to_string(rms) + ", SD " + std::to_string(sd_ref) + "); ";
    }
  }
  return v;
}

}  // namespace

TEST(SleepingEquivalence, ShippedDefaultAgreesWithAPairedEquivalenceTestOverEightPackings) {
  const auto beds = test::temp_dir("sleep-beds");
  std::vector<Quantities> off, on, aggressive;
  SceneDef shipped;
  for (int seed = 1; seed <= kPackings; ++seed) {
    const std::vector<SceneOverride> base = {parse_override("scene.seed=" + std::to_string(seed)),
                                             parse_override("output.times_s=[0.0, 0.05]"),
                                             parse_override("numerics.threads=1")};
    shipped = load_scene(test::tiny_scene_path(), base);
    SceneDef s = shipped;
    s.sleep.enabled = false;
    off.push_back(grow(s, beds));
    s.sleep = shipped.sleep;  // the shipped thresholds, switched on
    s.sleep.enabled = true;
    on.push_back(grow(s, beds));
    s.sleep.velocity_m_s = 50e-3;
    s.sleep.wake_radius_m = 2e-3;
    aggressive.push_back(grow(s, beds));
  }
  const Verdict v = compare(on, off);
  std::printf("sleeping at the shipped thresholds: %s %s\n", v.equivalent ? "equivalent" : "not equivalent", v.why.c_str());
  EXPECT_TRUE(v.equivalent || !shipped.sleep.enabled)
      << "sleeping is on by default but changes a reported quantity: " << v.why;
  const Verdict bad = compare(aggressive, off);
  EXPECT_FALSE(bad.equivalent) << "the negative control (50 mm/s, 2 mm wake radius) must fail the test";
  std::filesystem::remove_all(beds);
}

}  // namespace rootdem
