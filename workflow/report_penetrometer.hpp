#pragma once
// The penetrometer study of the validation report, an independent reference for Fig. 10: probes
// driven through the uniform scene's consolidated beds (the same seeds, so the same packings as the
// roots), their tip resistance against depth with the ensemble's 95 % band, each curve's depth
// trend (CI of the mean per-run slope above 0), the depth at which the resistance reaches the
// largest push of the root's growth spring (where the root must stall or turn) checked against
// the root runs, and the ratio of probe resistance to the root's cap reaction.
#include <optional>
#include <string>
#include <vector>

#include "workflow/penetration_trend.hpp"
#include "workflow/report_checks.hpp"
#include "workflow/report_ensemble.hpp"
#include "sim/scene.hpp"

namespace rootdem::workflow {

// One probe of the study. The runs: the root's mean tip speed and ten times slower; 1 mm (the
// root cap, about one grain) beside 10 mm; the wall's friction 0.5 beside the root's 0.025.
struct ProbeVariant {
  std::string name;        // e.g. "1mm_mu0.5"
  std::string label;       // for figures
  double diameter_mm = 1.0;
  double mu = 0.5;
  double speed_factor = 1.0;  // of the root's mean tip speed
  double depth_factor = 1.0;  // of the study's depth (the slow probe goes half as deep: it costs 10× per mm)
  bool root_like = false;     // the root's diameter, friction and speed: the stall prediction's curve
  bool reference = false;     // the standard metal probe: the resistance-to-root ratio's curve
};
std::vector<ProbeVariant> penetrometer_study();

// Overrides turning the uniform root scene into this probe's run (the bed stays the scene's).
std::vector<std::string> probe_overrides(const ProbeVariant& v, double speed_mm_s, double max_depth_mm);

// The roots' mean tip speed (mm/s): tip depth gained over the growth time, mean over the runs,
// rounded to 10 mm/s so that a re-run of the report reuses its probe runs; none without runs.
std::optional<double> mean_tip_speed_mm_s(const std::vector<EnsembleRun>& runs);

// The growth spring's largest push, at its maximum stiffness and pre-compressed length d_c:
// k_max (L0 − d_c) (3000 N/m × 0.617 mm ≈ 1.85 N in the paper scenes); and what it still pushes
// when the element is complete, k_max (L0 − d_e).
double growth_spring_max_force_N(const RootDef& r);
double growth_spring_end_force_N(const RootDef& r);
// The paper's stall rule as time: the spring is stiffened every stall_time until it reaches its
// maximum; a cap that has not completed one stall_time later is stalled.
double stall_window_s(const RootDef& r);
// Depth of the tip where the root first stalled: the start of the first window of `window_s` over
// which it grew by less than `min_growth_mm`; none when it never did.
std::optional<double> first_stall_depth_mm(const std::vector<TimeseriesSample>& rows, double window_s, double min_growth_mm);

// A finished probe ensemble: per-run records, per-run trends, the ensemble curves.
struct ProbeResult {
  ProbeVariant variant;
  double speed_mm_s = 0;
  std::vector<std::uint64_t> seeds;
  std::vector<std::vector<PenetrationRow>> runs;
  std::vector<double> slopes_N_per_mm;
  std::size_t planned = 0, failed = 0;
  EnsembleCurve tip, shaft;
};
ProbeResult probe_result(const ProbeVariant& v, double speed_mm_s, const Ensemble& e, double max_depth_mm);

// Checks: one depth trend per probe, and the stall-depth prediction against the root runs.
inline constexpr const char* kControlPenetrometerTrend =
    "Controls.PenetrometerWithoutGravityHasNoTrend (gravity off after consolidation: must fail)";
inline constexpr const char* kControlStallPrediction =
    "Controls.StallPredictionFromTheWrongProbeFails (the 10 mm probe's curve for a 1 mm root: must fail)";
Check probe_trend_check(const ProbeResult& p);

struct RootAdvance {
  std::uint64_t seed = 0;
  double max_tip_depth_mm = 0;
  std::optional<double> first_stall_depth_mm;
  double floor_depth_mm = 0;  // depth of the box floor below the surface
};
// `reach`: where the probe's curve reaches the push the spring still gives, at its stiffest, when
// the new element completes (growth_spring_end_force_N). Contradictions: a root that stalled
// shallower than the earliest depth where the probe's band can reach that push (soil weaker than the push, yet stalled; stalls within 5 mm of the floor
// excepted), and a root whose tip went deeper than where the band's lower edge reaches it (soil
// stronger than the push, yet passed). Passes with none; needs at least 3 root runs.
Check stall_prediction_check(const ForceDepth& reach, double curve_max_depth_mm, const std::vector<RootAdvance>& roots);

// Per seed present in both: mean probe tip force over the common depth range past both entry
// transients, divided by the mean cap reaction of that seed's root over the same range.
struct ResistanceRatio {
  std::vector<double> per_seed;
  double from_mm = 0, to_mm = 0;
  MeanCi stats;
};
ResistanceRatio resistance_ratio(const ProbeResult& probe, const std::vector<EnsembleRun>& roots);

}  // namespace rootdem::workflow
