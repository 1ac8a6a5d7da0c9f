// The validation report's statistics and checks against hand-computed values: means with Student-t
// intervals, paired differences, the decision rules, the verdict and exit status, the layer windows,
// the straight counterpart, the stall window, the penetrometer's curves and the stall prediction;
// and the negative controls of the instrument checks (Koch curve) that need no simulation.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/box_dimension.hpp"
#include "analysis/exact_fractals.hpp"
#include "analysis/koch_curve.hpp"
#include "workflow/ensemble_stats.hpp"
#include "workflow/penetration_trend.hpp"
#include "workflow/report_calibration.hpp"
#include "workflow/report_checks.hpp"
#include "workflow/report_penetrometer.hpp"
#include "workflow/root_checks.hpp"
#include "workflow/root_geometry.hpp"

namespace rootdem::workflow {

namespace {

// A root of `n` 1 mm disks from (x0, y0) along the given steps (mm).
Snapshot chain_snapshot(const std::vector<std::pair<double, double>>& points, std::optional<double> interface_y = std::nullopt) {
  Snapshot s;
  s.box_width_mm = 200;
  s.box_height_mm = 250;
  s.surface_y_mm = 240;
  s.interface_y_mm = interface_y;
  for (const auto& [x, y] : points) {
    s.root_chain.push_back(static_cast<std::uint32_t>(s.disks.size()));
    s.disks.push_back({float(x), float(y), 0.5f, DiskKind::Root, 0, 0});
  }
  return s;
}

std::vector<std::pair<double, double>> vertical(double x, double y_top, double y_bottom, double step) {
  std::vector<std::pair<double, double>> p;
  for (double y = y_top; y >= y_bottom - 1e-9; y -= step) p.push_back({x, y});
  return p;
}

}  // namespace

TEST(EnsembleStats, MeanAndStudentIntervalByHand) {
  // 1..5: mean 3, sd √2.5 = 1.581139, t(0.975, 4) = 2.776445, half-width 2.776445·1.581139/√5 = 1.963243.
  const MeanCi m = mean_ci({1, 2, 3, 4, 5});
  EXPECT_EQ(m.n, 5u);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.sd, 1.5811388, 1e-7);
  ASSERT_TRUE(m.has_ci());
  EXPECT_NEAR(*m.ci95_half, 1.9632432, 1e-6);
  EXPECT_NEAR(t975(4), 2.7764451, 1e-6);
  EXPECT_NEAR(t975(2), 4.3026527, 1e-6);
  EXPECT_FALSE(mean_ci({7.0}).has_ci());
  EXPECT_EQ(mean_ci({}).n, 0u);
}

TEST(EnsembleStats, PairedDifferenceCancelsWhatThePairsShare) {
  // a − b = {1, 3, 5}: mean 3, sd 2, half-width 4.302653·2/√3 = 4.968275.
  const MeanCi d = paired_difference_ci({2, 4, 6}, {1, 1, 1});
  EXPECT_DOUBLE_EQ(d.mean, 3.0);
  EXPECT_NEAR(d.sd, 2.0, 1e-12);
  EXPECT_NEAR(*d.ci95_half, 4.9682747, 1e-6);
  // Large shared offsets, small consistent differences: unpaired would not decide, paired does.
  const MeanCi p = paired_difference_ci({10.1, 20.1, 30.1}, {10.0, 20.0, 30.0});
  EXPECT_NEAR(p.mean, 0.1, 1e-9);
  EXPECT_LT(*p.ci95_half, 1e-9);
  EXPECT_THROW(paired_difference_ci({1, 2}, {1}), std::invalid_argument);
}

TEST(EnsembleStats, IntervalAboveABoundIsStrict) {
  EXPECT_TRUE(ci_lies_above(mean_ci({1.0, 1.1, 0.9}), 0.0));
  EXPECT_FALSE(ci_lies_above(mean_ci({1.0, -1.0, 0.5}), 0.0));  // straddles
  EXPECT_FALSE(ci_lies_above(mean_ci({0.0, 0.0, 0.0}), 0.0));   // touches: zero does not pass "> 0"
  EXPECT_FALSE(ci_lies_above(mean_ci({5.0}), 0.0));             // no interval
}

TEST(ReportChecks, CiAboveDecidesOnTheIntervalNotTheMean) {
  const Check up = ci_above("up", CheckKind::validation, "", mean_ci({0.02, 0.03, 0.025, 0.028}), 0.0);
  EXPECT_EQ(up.passed(), std::optional<bool>(true));
  EXPECT_GT(*up.margin(), 0.0);
  // Mean +1e-5 but no significance: fails (the old "slope >= 0" passed it).
  const Check noise = ci_above("noise", CheckKind::validation, "", mean_ci({1e-3, -1e-3, 3e-5, 0.0}), 0.0);
  EXPECT_GT(*noise.value, 0.0);
  EXPECT_EQ(noise.passed(), std::optional<bool>(false));
  EXPECT_LT(*noise.margin(), 0.0);
  // An always-zero reaction fails.
  EXPECT_EQ(ci_above("zero", CheckKind::validation, "", mean_ci({0, 0, 0, 0}), 0.0).passed(), std::optional<bool>(false));
}

TEST(ReportChecks, TooFewRunsIsInconclusiveNeverPassed) {
  const Check c = ci_above("few", CheckKind::validation, "", mean_ci({1.0, 1.1}), 0.0);
  EXPECT_TRUE(c.skipped());
  EXPECT_EQ(c.skip, SkipKind::inconclusive);
  EXPECT_FALSE(c.passed().has_value());
  EXPECT_NE(c.skip_reason.find("2 runs"), std::string::npos) << c.skip_reason;
}

TEST(ReportChecks, CalibratedQuantitiesAreShownNeverDecided) {
  const Check c = calibrated("tip", "", mean_ci({160, 170, 180}), {150, 200});
  EXPECT_EQ(c.kind, CheckKind::calibrated);
  EXPECT_FALSE(c.passed().has_value());
  EXPECT_FALSE(c.margin().has_value());
  CheckList list;
  list.add(c);
  const auto j = list.to_json();
  EXPECT_TRUE(j[0]["passed"].is_null());
  EXPECT_EQ(j[0]["kind"], "calibrated");
  EXPECT_EQ(j[0]["target"][1], 200.0);
}

TEST(ReportChecks, WithinAndCiWithin) {
  EXPECT_EQ(within("k", CheckKind::validation, "", 1.27, 1.2619, 0.02).passed(), std::optional<bool>(true));
  EXPECT_EQ(within("k", CheckKind::validation, "", 1.29, 1.2619, 0.02).passed(), std::optional<bool>(false));
  EXPECT_EQ(within("k", CheckKind::validation, "", std::nullopt, 1.2619, 0.02).passed(), std::optional<bool>(false));
  // Mean 0.005 inside ±0.02, but the interval reaches past it: fails.
  EXPECT_EQ(ci_within("p", CheckKind::consistency, "", mean_ci({0.03, -0.02, 0.005}), 0, 0.02).passed(), std::optional<bool>(false));
  EXPECT_EQ(ci_within("p", CheckKind::consistency, "", mean_ci({0.004, 0.006, 0.005}), 0, 0.02).passed(), std::optional<bool>(true));
}

TEST(ReportChecks, VerdictAndExitStatusTellPassedFromNothingEvaluated) {
  const Check pass = ci_above("a", CheckKind::validation, "", mean_ci({1, 1.1, 0.9}), 0.0);
  const Check fail = ci_above("b", CheckKind::validation, "", mean_ci({1, -1, 0}), 0.0);
  const Check few = ci_above("c", CheckKind::validation, "", mean_ci({1}), 0.0);
  {
    CheckList l;
    l.add(pass);
    EXPECT_EQ(l.verdict(), ReportVerdict::passed);
    EXPECT_EQ(exit_status(l.verdict()), 0);
    EXPECT_NE(l.summary_line().find("all evaluated checks passed"), std::string::npos);
  }
  {
    CheckList l;
    l.add(pass);
    l.add(fail);
    l.add(few);
    EXPECT_EQ(l.verdict(), ReportVerdict::failed);
    EXPECT_EQ(exit_status(l.verdict()), 1);
    EXPECT_EQ(l.failed(), 1u);
    EXPECT_EQ(l.skipped(), 1u);
  }
  {
    CheckList l;
    l.add(pass);
    l.add(few);
    EXPECT_EQ(l.verdict(), ReportVerdict::inconclusive);
    EXPECT_EQ(exit_status(l.verdict()), 5);
  }
  {
    CheckList l({"all"});
    l.add(pass);
    l.add(calibrated("t", "", mean_ci({1, 2, 3}), {0, 5}));
    EXPECT_EQ(l.passed(), 0u);
    EXPECT_EQ(l.skipped(), 2u);  // the calibrated entry is left out too
    EXPECT_EQ(l.verdict(), ReportVerdict::nothing_evaluated);
    EXPECT_EQ(exit_status(l.verdict()), 5);
    EXPECT_NE(l.summary_line().find("NOTHING EVALUATED"), std::string::npos);
  }
}

TEST(ReportChecks, KochCheckFailsOnOtherCurves) {
  // The instrument check's negative controls: the same rule on a straight line (D = 1) and on the
  // Sierpinski gasket (D = 1.585) must fail, on the Koch curve pass.
  const auto koch_check = [](const cv::Mat& img) {
    const analysis::BoxDimension d = analysis::box_counting_dimension(img);
    return within("koch_curve_dimension", CheckKind::validation, "", d.has_estimate ? std::optional<double>(d.fractal_dimension) : std::nullopt,
                  analysis::kKochDimension, 0.02);
  };
  EXPECT_EQ(koch_check(analysis::koch_curve(1024)).passed(), std::optional<bool>(true));
  EXPECT_EQ(koch_check(analysis::testing::straight_line(1024, 30.0)).passed(), std::optional<bool>(false));
  EXPECT_EQ(koch_check(analysis::testing::sierpinski_gasket(1024)).passed(), std::optional<bool>(false));
}

TEST(RootGeometry, LayerWindowsOfAStraightRootAreEqualAndOne) {
  // Vertical root from y = 200 to 100 mm, interface at 150 mm, 10 prescribed elements at the top.
  const Snapshot s = chain_snapshot(vertical(100, 200, 100, 0.5), 150.0);
  const LayerWindows w = layer_windows(s, 10);
  ASSERT_TRUE(w.measured) << w.why;
  EXPECT_NEAR(w.grown_above_mm, 200 - 4.5 - 150, 1e-6);  // the grown part starts at the 10th element (y = 195.5)
  EXPECT_NEAR(w.grown_below_mm, 50, 1e-6);
  EXPECT_NEAR(w.window_mm, 45.5, 1e-6);
  EXPECT_NEAR(w.tortuosity_top, 1.0, 1e-9);
  EXPECT_NEAR(w.tortuosity_bottom, 1.0, 1e-9);
  EXPECT_NEAR(w.log_ratio(), 0.0, 1e-9);
}

TEST(RootGeometry, LayerWindowsSeeAZigzagBelowTheInterface) {
  auto p = vertical(100, 200, 150, 0.5);
  // Below 150 mm: a zigzag of 45° steps (tortuosity √2 over whole periods).
  for (int k = 1; k <= 80; ++k) p.push_back({100 + ((k / 10) % 2 ? 10 - k % 10 : k % 10) * 0.5, 150 - k * 0.5});
  const LayerWindows w = layer_windows(chain_snapshot(p, 150.0), 2);
  ASSERT_TRUE(w.measured) << w.why;
  EXPECT_NEAR(w.tortuosity_top, 1.0, 1e-6);
  EXPECT_GT(w.tortuosity_bottom, 1.3);
  EXPECT_GT(w.log_ratio(), 0.25);
}

TEST(RootGeometry, LayerWindowsSayWhyWhenTheRootStopsShort) {
  const LayerWindows above = layer_windows(chain_snapshot(vertical(100, 200, 160, 0.5), 150.0), 10);
  EXPECT_FALSE(above.measured);
  EXPECT_NE(above.why.find("did not reach the bottom layer"), std::string::npos) << above.why;
  const LayerWindows shallow = layer_windows(chain_snapshot(vertical(100, 200, 145, 0.5), 150.0), 10);
  EXPECT_FALSE(shallow.measured);
  EXPECT_NE(shallow.why.find("shorter than 10 mm"), std::string::npos) << shallow.why;
  EXPECT_FALSE(layer_windows(chain_snapshot(vertical(100, 200, 100, 0.5)), 10).measured);  // no interface
}

TEST(RootGeometry, StraightCounterpartKeepsLengthRadiiAndHeading) {
  auto p = vertical(100, 200, 150, 0.5);
  for (int k = 1; k <= 40; ++k) p.push_back({100 + (k % 4 < 2 ? 0.5 : -0.5) * (k % 2), 150 - k * 0.4});
  const Snapshot root = chain_snapshot(p);
  const Snapshot line = straight_counterpart(root);
  ASSERT_EQ(line.root_chain.size(), root.root_chain.size());
  const RootGeometry a = root_geometry(root), b = root_geometry(line);
  EXPECT_NEAR(a.path_mm, b.path_mm, 1e-3);
  EXPECT_NEAR(b.tortuosity, 1.0, 1e-6);
  EXPECT_GT(a.tortuosity, 1.0);
  // A root that is already straight is its own counterpart (up to float rounding).
  const Snapshot straight = chain_snapshot(vertical(100, 200, 150, 0.5));
  const Snapshot same = straight_counterpart(straight);
  for (std::size_t k = 0; k < straight.disks.size(); ++k) {
    EXPECT_NEAR(same.disks[k].x_mm, straight.disks[k].x_mm, 1e-4);
    EXPECT_NEAR(same.disks[k].y_mm, straight.disks[k].y_mm, 1e-4);
  }
}

TEST(StallRule, WindowAndFirstStallFromTheTimeSeries) {
  RootDef r;
  r.virtual_spring_kn_N_m = 1000;
  r.max_virtual_spring_kn_N_m = 3000;
  r.stiffening_factor = 1.5;
  r.stall_time_s = 0.025;
  // 1000 → 1500 → 2250 → 3000: three stiffenings, then one more stall time.
  EXPECT_NEAR(stall_window_s(r), 0.1, 1e-12);
  r.spring_natural_length_m = 0.6667e-3;
  r.precompressed_length_m = 0.05e-3;
  r.extended_length_m = 0.3333e-3;
  EXPECT_NEAR(growth_spring_max_force_N(r), 1.8501, 1e-4);  // the 3000 N/m × 0.617 mm
  EXPECT_NEAR(growth_spring_end_force_N(r), 1.0002, 1e-4);
  std::vector<TimeseriesSample> rows;
  for (int k = 0; k <= 80; ++k) {
    const double t = k * 0.0025;
    const double len = t < 0.1 ? 300 * t : 30.0;  // grows, then stops at t = 0.1 s
    rows.push_back({t, 0, len, 20 + len, 0});
  }
  const auto s = first_stall_depth_mm(rows, 0.05, 0.3333);
  ASSERT_TRUE(s);
  EXPECT_NEAR(*s, 50.0, 1e-9);  // the window starting where the growth stopped: 20 mm + 30 mm grown
  rows.resize(40);
  EXPECT_FALSE(first_stall_depth_mm(rows, 0.05, 0.3333));
}

TEST(PenetrationTrend, SlopeCurveAndTheDepthThatReachesAForce) {
  std::vector<PenetrationRow> a, b;
  for (int k = 0; k <= 100; ++k) {
    a.push_back({0, double(k), 0.01 * k, 0, 0, 0});
    b.push_back({0, double(k), 0.01 * k + 0.1, 0, 0, 0});
  }
  const auto t = tip_force_trend(a, 10.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->slope_N_per_mm, 0.01, 1e-12);
  EXPECT_EQ(t->rows, 91u);
  EXPECT_FALSE(tip_force_trend(std::vector<PenetrationRow>(a.begin(), a.begin() + 12), 10.0));
  const EnsembleCurve c = ensemble_curve({depth_series(a, CurveQuantity::tip_force), depth_series(b, CurveQuantity::tip_force)}, 2.0, 100.0);
  ASSERT_FALSE(c.depth_mm.empty());
  // At 50 mm: bin [49, 51) holds depths 49 and 50: run means 0.495 and 0.595, mean 0.545; two
  // runs differing by 0.1: sd 0.0707, half-width t(0.975, 1)·0.0707/√2 = 12.706·0.05 = 0.6353.
  const auto k50 = static_cast<std::size_t>(std::find(c.depth_mm.begin(), c.depth_mm.end(), 50.0) - c.depth_mm.begin());
  EXPECT_NEAR(c.mean[k50], 0.545, 1e-9);
  EXPECT_NEAR(c.high[k50] - c.mean[k50], 0.63531, 1e-4);
  const ForceDepth f = depth_reaching(c, 0.8);
  ASSERT_TRUE(f.mean_mm && f.earliest_mm);
  EXPECT_NEAR(*f.mean_mm, 76.0, 1e-9);  // bin 76: (0.755 + 0.855) / 2 = 0.805
  EXPECT_LT(*f.earliest_mm, *f.mean_mm);
  // Bin edges, not centres: the upper band first reaches 0.8 in bin 12 ([11, 13): 0.165 + 0.6353),
  // so the earliest depth is 11 mm; the lower band never does within the curve (its mean stops at 1.045).
  EXPECT_NEAR(*f.earliest_mm, 11.0, 1e-9);
  EXPECT_FALSE(f.latest_mm);
  EXPECT_FALSE(depth_reaching(c, 5.0).mean_mm);
}

TEST(StallPrediction, ContradictionsAreCountedBothWays) {
  ForceDepth reach{1.85, 60.0, 80.0, 100.0};
  std::vector<RootAdvance> roots{{1, 90.0, std::nullopt, 200}, {2, 70.0, 65.0, 200}, {3, 95.0, 75.0, 200}};
  EXPECT_EQ(stall_prediction_check(reach, 150, roots).passed(), std::optional<bool>(true));
  roots.push_back({4, 120.0, std::nullopt, 200});  // pushed past the depth where the soil is surely stronger
  roots.push_back({5, 40.0, 30.0, 200});           // stalled where the soil is weaker than the push
  roots.push_back({6, 99.0, 97.0, 100});           // stalled on the floor: not the soil's doing
  const Check c = stall_prediction_check(reach, 150, roots);
  EXPECT_EQ(c.passed(), std::optional<bool>(false));
  EXPECT_DOUBLE_EQ(*c.value, 2.0);
  // Never reached within the curve: every stall above the curve's end contradicts.
  EXPECT_EQ(stall_prediction_check({1.85, std::nullopt, std::nullopt, std::nullopt}, 150, {{1, 90, 50.0, 200}, {2, 90, std::nullopt, 200}, {3, 90, std::nullopt, 200}}).passed(),
            std::optional<bool>(false));
  EXPECT_TRUE(stall_prediction_check(reach, 150, {{1, 90, std::nullopt, 200}}).skipped());
}

TEST(RootChecks, CaseNotRunIsNotRequestedAndEndedEarlyIsInconclusive) {
  RootCase absent;
  absent.name = "two_layer";
  absent.requested = false;
  absent.layered = true;
  RootCase early;
  early.name = "uniform";
  for (int k = 0; k < 4; ++k) {
    RootRun r;
    r.seed = k + 1;
    r.finished = k != 2;
    r.d_root = 1.05 + 0.01 * k;
    r.d_line = 1.01;
    r.cap_slope_N_per_mm = 1e-3;
    early.runs.push_back(r);
  }
  CheckList l;
  add_root_checks(l, {early, absent});
  for (const Check& c : l.checks()) {
    EXPECT_TRUE(c.skipped()) << c.name;
    if (c.name.rfind("two_layer", 0) == 0) EXPECT_EQ(c.skip, SkipKind::not_requested) << c.name;
    else EXPECT_EQ(c.skip, SkipKind::inconclusive) << c.name << ": " << c.skip_reason;
  }
  EXPECT_EQ(l.verdict(), ReportVerdict::nothing_evaluated);
  // All four finished: the D difference is decided, and a calibrated quantity is shown instead.
  early.runs[2].finished = true;
  early.calibrated_quantities = {"cap_reaction_N"};
  CheckList m;
  add_root_checks(m, {early});
  EXPECT_EQ(m.find("uniform_root_is_not_a_line")->passed(), std::optional<bool>(true));
  EXPECT_EQ(m.find("uniform_cap_reaction_rises_with_depth")->kind, CheckKind::calibrated);
}

TEST(Calibration, QuantitiesAreReadAtTheirTime) {
  EnsembleRun run;
  run.ok = true;
  run.seed = 3;
  run.summary = {{"tortuosity", 1.2}};
  for (int k = 0; k <= 8; ++k) run.timeseries.push_back({k * 0.025, 0, 0, 40.0 + 20 * k, 0});
  CalibrationDef tip{"root.supply_limit_mm_s", "tip_depth_mm", 0.20, {150, 200}};
  EXPECT_DOUBLE_EQ(*calibrated_quantity(run, tip), 200.0);
  CalibrationDef late{"root.supply_limit_mm_s", "tip_depth_mm", 0.30, {150, 200}};
  EXPECT_FALSE(calibrated_quantity(run, late));
  CalibrationDef tort{"root.direction_span_mm", "tortuosity", std::nullopt, {1, 1.5}};
  EXPECT_DOUBLE_EQ(*calibrated_quantity(run, tort), 1.2);
  EXPECT_EQ(calibrated_check_name("uniform", tip), "uniform_calibrated_tip_depth_mm_at_0.20s");
  CheckList l;
  add_calibrated_checks(l, "uniform", true, {tip}, {run, run, run});
  EXPECT_EQ(l.checks().front().kind, CheckKind::calibrated);
  EXPECT_FALSE(l.checks().front().passed().has_value());
}

}  // namespace rootdem::workflow

namespace rootdem::workflow {

TEST(EnsembleStats, WelchDifferenceByHand) {
  // a = {1, 2, 3}: mean 2, variance 1; b = {0, 0, 1, 1}: mean 0.5, variance 1/3. SE² = 1/3 + 1/12
  // = 0.416667; Welch dof = 0.416667² / ((1/3)²/2 + (1/12)²/3) = 3.0; t(0.975, 3) = 3.182446;
  // half-width 3.1824463 · 0.6454972 = 2.054260.
  const MeanCi d = welch_difference_ci({1, 2, 3}, {0, 0, 1, 1});
  EXPECT_DOUBLE_EQ(d.mean, 1.5);
  EXPECT_NEAR(d.sd, 0.6454972, 1e-6);
  ASSERT_TRUE(d.has_ci());
  EXPECT_NEAR(*d.ci95_half, 2.054260, 1e-5);
  EXPECT_EQ(d.n, 7u);
  EXPECT_FALSE(welch_difference_ci({1, 2}, {3}).has_ci());
}

}  // namespace rootdem::workflow

namespace rootdem::workflow {

namespace {

// A run whose windows above and below the interface have the given tortuosities.
RootRun windowed(std::uint64_t seed, double top, double bottom) {
  RootRun r;
  r.seed = seed;
  r.finished = true;
  r.windows.measured = true;
  r.windows.window_mm = 20;
  r.windows.tortuosity_top = top;
  r.windows.tortuosity_bottom = bottom;
  return r;
}

Check meander_of(const std::vector<RootRun>& layered, const std::vector<RootRun>& uniform) {
  RootCase c;
  c.name = "two_layer";
  c.layered = true;
  c.runs = layered;
  c.reference = uniform;
  c.reference_run = true;
  CheckList l;
  add_root_checks(l, {c});
  return *l.find("two_layer_bottom_meanders_more");
}

}  // namespace

TEST(RootChecks, MeanderCheckSubtractsTheUniformRootsAtTheSameDepth) {
  // In both soils the deeper window meanders a little more (as the small-scene runs show); only a
  // bottom layer that adds to it passes.
  std::vector<RootRun> uniform, same, more;
  for (int k = 0; k < 6; ++k) {
    uniform.push_back(windowed(k + 1, 1.05, 1.10 + 0.01 * (k % 3)));
    same.push_back(windowed(k + 1, 1.05, 1.10 + 0.01 * ((k + 1) % 3)));
    more.push_back(windowed(k + 1, 1.05, 1.40 + 0.02 * (k % 3)));
  }
  const Check positive = meander_of(more, uniform);
  EXPECT_EQ(positive.passed(), std::optional<bool>(true)) << positive.details.dump();
  const Check negative = meander_of(same, uniform);
  EXPECT_EQ(negative.passed(), std::optional<bool>(false)) << negative.details.dump();
  // The within-root difference alone would have passed the negative case: ln(1.11/1.05) > 0 in every run.
  EXPECT_GT(mean_ci({std::log(1.10 / 1.05), std::log(1.11 / 1.05), std::log(1.12 / 1.05)}).low(), 0.0);
  // Without the uniform case there is no reference: inconclusive, not passed.
  RootCase alone;
  alone.name = "two_layer";
  alone.layered = true;
  alone.runs = more;
  CheckList l;
  add_root_checks(l, {alone});
  EXPECT_EQ(l.find("two_layer_bottom_meanders_more")->skip, SkipKind::inconclusive);
}

}  // namespace rootdem::workflow

namespace rootdem::workflow {

TEST(CapReactionSlope, OnlyRowsWithTheTipInTheSoilCount) {
  // A flat 0.15 N in the soil, then the root grows out of it (tip above the surface, no reaction):
  // the zeros at negative depths must not make the reaction "rise with depth".
  std::vector<TimeseriesRow> rows;
  for (int k = 1; k <= 20; ++k) {
    TimeseriesRow r;
    r.t_sim_s = 0.001 * k;
    r.tip_depth_mm = 10.0 + k;
    r.cap_reaction_N = 0.15;
    rows.push_back(r);
  }
  for (int k = 1; k <= 20; ++k) {
    TimeseriesRow r;
    r.t_sim_s = 0.02 + 0.001 * k;
    r.tip_depth_mm = -2.0 * k;
    r.cap_reaction_N = 0.0;
    rows.push_back(r);
  }
  EXPECT_NEAR(cap_reaction_depth_slope(rows), 0.0, 1e-12);
  // In the soil, a reaction rising 0.002 N/mm is found as such.
  for (int k = 0; k < 20; ++k) rows[k].cap_reaction_N = 0.1 + 0.002 * rows[k].tip_depth_mm;
  EXPECT_NEAR(cap_reaction_depth_slope(rows), 0.002, 1e-12);
}

}  // namespace rootdem::workflow
