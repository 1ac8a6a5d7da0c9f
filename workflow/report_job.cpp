#include "workflow/report_job.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <opencv2/core/utils/logger.hpp>

#include "analysis/box_dimension.hpp"
#include "analysis/koch_curve.hpp"
#include "analysis/measurement_json.hpp"
#include "workflow/ensemble_stats.hpp"
#include "workflow/report_calibration.hpp"
#include "workflow/report_checks.hpp"
#include "workflow/report_ensemble.hpp"
#include "workflow/force_figures.hpp"
#include "workflow/report_figures.hpp"
#include "workflow/report_html.hpp"
#include "workflow/report_measure.hpp"
#include "workflow/report_penetrometer.hpp"
#include "workflow/report_progress.hpp"
#include "workflow/report_provenance.hpp"
#include "workflow/root_checks.hpp"
#include "workflow/root_measure.hpp"
#include "workflow/scene_stability.hpp"
#include "workflow/side_by_side.hpp"
#include "common/atomic_file.hpp"
#include "common/binary_io.hpp"
#include "common/error.hpp"
#include "sim/scene_toml.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;
namespace an = rootdem::analysis;
using nlohmann::json;

namespace {

constexpr int kKochSizePx = 1024;
// The probes go this far below the deepest root tip of the uniform runs (the comparison region).
constexpr double kProbeBeyondRoot_mm = 10.0;
// Literature for the probe-to-root ratio (penetrometer resistance over the root's own).
constexpr double kLiteratureRatioLow = 2.0, kLiteratureRatioHigh = 8.0;
constexpr const char* kLiteratureRatioSource =
    "Bengough & Mullins 1990, J. Soil Sci. 41:341-358 (review): penetrometers overestimate the resistance to root "
    "growth by a factor of 2 to 8; Bengough & Mullins 1991, Plant and Soil 131:59-66: a 1 mm, 30° semi-angle probe "
    "met 4.5-7.5 times the maize root's penetration resistance, a 5° probe about the root's once its friction was "
    "subtracted (friction is much of the excess: Bengough, Mullins & Wilson 1997, Eur. J. Soil Sci. 48:603)";

json stats(const std::vector<double>& v) { return to_json(mean_ci(v), v); }

std::string fnv_hex(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(text.data(), text.size())));
  return hex;
}

std::vector<fs::path> photo_files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (e.is_regular_file() && (ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".tif" || ext == ".tiff"))
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The photograph the side-by-side figure uses: the first with a hand trace, else the first.
fs::path comparison_photo(const std::vector<fs::path>& photos) {
  for (const auto& p : photos)
    if (fs::is_regular_file(fs::path(p).replace_extension(".rsml"))) return p;
  return photos.front();
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

json dimension_row(const std::string& what, const std::string& source, const std::vector<double>& values,
                   std::optional<double> paper) {
  json r = stats(values);
  r["what"] = what;
  r["source"] = source;
  r["paper"] = paper ? json(*paper) : json(nullptr);
  return r;
}

json curve_json(const EnsembleCurve& c) {
  return {{"depth_mm", c.depth_mm}, {"mean", c.mean}, {"low", c.low}, {"high", c.high}, {"runs", c.runs}};
}

// One root case measured: the checks' view, report.json's rows and statistics, figure runs.
struct CaseOutcome {
  RootCase checks;
  std::vector<RootAdvance> advances;
  std::vector<FigureRun> figures;
  std::vector<double> pipeline_differences;
  std::size_t pipeline_runs = 0, pipeline_missed = 0;
  json pipeline_rows = json::array();
};

CaseOutcome measure_case(const Ensemble& e, const SceneDef& scene, const fs::path& out, RendererPool& pool, json& report) {
  CaseOutcome c;
  c.checks.name = e.name;
  c.checks.layered = e.name == "two_layer";
  c.checks.calibrated_quantities = calibrated_quantities(scene.calibration);
  const double window = stall_window_s(scene.root);
  json runs = json::array();
  std::vector<double> d, d_line, d_diff, d_top, d_bottom, slope, tip020, tip, length;
  for (const EnsembleRun& r : e.runs) {
    MeasuredRun m = measure_run(r, e.name, out, scene.root.initial_elements, window, scene.root.extended_length_m * 1e3, pool);
    c.checks.runs.push_back(m.checks);
    runs.push_back(m.row);
    if (!r.ok) continue;
    c.advances.push_back(m.advance);
    if (m.figure) c.figures.push_back(*m.figure);
    ++c.pipeline_runs;
    if (m.pipeline_difference) c.pipeline_differences.push_back(*m.pipeline_difference);
    if (!m.pipeline_found_root || !m.pipeline_difference) ++c.pipeline_missed;
    c.pipeline_rows.push_back({{"case", e.name}, {"seed", r.seed}, {"difference", m.row["photo_pipeline_vs_mask"]["difference"]}});
    const RootRun& k = m.checks;
    if (k.d_root) d.push_back(*k.d_root);
    if (k.d_line) d_line.push_back(*k.d_line);
    if (k.d_root && k.d_line) d_diff.push_back(*k.d_root - *k.d_line);
    if (k.d_top) d_top.push_back(*k.d_top);
    if (k.d_bottom) d_bottom.push_back(*k.d_bottom);
    if (k.cap_slope_N_per_mm) slope.push_back(*k.cap_slope_N_per_mm);
    if (auto t = tip_depth_at(r.timeseries, 0.20)) tip020.push_back(*t);
    if (m.row.contains("tip_depth_mm") && m.row["tip_depth_mm"].is_number()) tip.push_back(m.row["tip_depth_mm"].get<double>());
    if (m.row.contains("root_length_mm") && m.row["root_length_mm"].is_number())
      length.push_back(m.row["root_length_mm"].get<double>());
  }
  const std::size_t done = static_cast<std::size_t>(std::count_if(e.runs.begin(), e.runs.end(), [](auto& r) { return r.ok; }));
  json st = {{"fractal_dimension", stats(d)},
             {"straight_counterpart_dimension", stats(d_line)},
             {"dimension_minus_line", stats(d_diff)},
             {"fractal_dimension_top", stats(d_top)},
             {"fractal_dimension_bottom", stats(d_bottom)},
             {"cap_reaction_depth_slope_N_per_mm", stats(slope)},
             {"tip_depth_at_0.20s_mm", stats(tip020)},
             {"tip_depth_mm", stats(tip)},
             {"root_length_mm", stats(length)}};
  if (c.checks.layered) {
    const MeanCi diff = layer_dimension_difference(c.checks);
    std::vector<double> ratios;
    for (const auto& r : c.checks.runs)
      if (r.finished && r.windows.measured) ratios.push_back(r.windows.log_ratio());
    st["dimension_bottom_minus_top"] = to_json(diff, {});
    st["dimension_bottom_minus_top"]["paper"] = kPaperBottomD - kPaperTopD;
    st["log_tortuosity_ratio_bottom_top"] = stats(ratios);
  }
  report["ensembles"][e.name] = {{"scene", e.scene.string()}, {"dir", fs::relative(e.dir, out).string()}, {"runs", runs},
                                 {"finished", done}, {"wall_time_s", e.wall_time_s}, {"stats", st}};
  return c;
}

// The uniform scene with every report override and the probe's own.
struct ProbePlan {
  ProbeVariant variant;
  Ensemble ensemble;
};

std::vector<ProbePlan> plan_probes(const ReportOptions& o, const std::vector<std::string>& overrides, double speed_mm_s,
                                   double max_depth_mm) {
  std::vector<ProbePlan> plans;
  for (const ProbeVariant& v : penetrometer_study()) {
    if (!o.probes.empty() && std::find(o.probes.begin(), o.probes.end(), v.name) == o.probes.end()) continue;
    std::vector<std::string> ov = overrides;
    for (const auto& s : probe_overrides(v, speed_mm_s, max_depth_mm)) ov.push_back(s);
    ov.insert(ov.end(), o.probe_overrides.begin(), o.probe_overrides.end());
    plans.push_back({v, plan_ensemble("penetrometer_" + v.name, o.scene_uniform, o.seed_count(), ov, o.out)});
  }
  return plans;
}

// The penetrometer study's checks and report.json section.
struct ProbeOutcome {
  std::vector<ProbeResult> results;
  json figure_data;
};

ProbeOutcome penetrometer_study_outcome(std::vector<ProbePlan>& plans, double speed_mm_s, double max_depth_mm,
                                        const SceneDef& uniform, const Ensemble* uniform_runs,
                                        const std::vector<RootAdvance>& advances, CheckList& checks, json& report) {
  ProbeOutcome po;
  json section = {{"root_speed_mm_s", speed_mm_s}, {"max_depth_mm", max_depth_mm}, {"probes", json::array()}};
  const double f_max = growth_spring_max_force_N(uniform.root);
  const double f_end = growth_spring_end_force_N(uniform.root);
  section["growth_spring_max_force_N"] = f_max;
  section["growth_spring_end_force_N"] = f_end;
  for (ProbePlan& p : plans) {
    ProbeResult r = probe_result(p.variant, speed_mm_s, p.ensemble, max_depth_mm);
    Check trend = probe_trend_check(r);
    json entry = {{"name", r.variant.name}, {"label", r.variant.label}, {"diameter_mm", r.variant.diameter_mm},
                  {"mu", r.variant.mu}, {"speed_mm_s", r.speed_mm_s}, {"runs", r.runs.size()},
                  {"failed", r.failed}, {"slopes", stats(r.slopes_N_per_mm)}, {"tip", curve_json(r.tip)},
                  {"shaft", curve_json(r.shaft)}, {"root_like", r.variant.root_like}, {"reference", r.variant.reference},
                  {"dir", fs::relative(p.ensemble.dir, p.ensemble.dir.parent_path().parent_path()).string()}};
    section["probes"].push_back(entry);
    checks.add(std::move(trend));
    po.results.push_back(std::move(r));
  }
  const auto root_like = std::find_if(po.results.begin(), po.results.end(), [](const ProbeResult& r) { return r.variant.root_like; });
  const auto reference = std::find_if(po.results.begin(), po.results.end(), [](const ProbeResult& r) { return r.variant.reference; });
  if (root_like != po.results.end()) {
    // The spring must carry the new element to d_e, where it pushes only f_end at its stiffest:
    // where the soil resists more than that, the element cannot complete — the root must stall or
    // turn. (f_max, at d_c, is the most it can push at all: drawn, but not what stops growth.)
    const ForceDepth reach = depth_reaching(root_like->tip, f_end);
    const double curve_max = root_like->tip.depth_mm.empty() ? 0.0 : root_like->tip.depth_mm.back();
    Check c = stall_prediction_check(reach, curve_max, advances);
    if (!uniform_runs) c = not_requested(std::move(c), "uniform case not run (--cases): no roots to test the prediction on");
    section["stall_prediction"] = c.details;
    checks.add(std::move(c));
  }
  if (reference != po.results.end() && uniform_runs) {
    const ResistanceRatio ratio = resistance_ratio(*reference, uniform_runs->runs);
    section["ratio_to_cap_reaction"] = {{"probe", reference->variant.name}, {"per_seed", ratio.per_seed},
                                        {"from_depth_mm", ratio.from_mm}, {"to_depth_mm", ratio.to_mm},
                                        {"stats", to_json(ratio.stats, ratio.per_seed)},
                                        {"literature_range", {kLiteratureRatioLow, kLiteratureRatioHigh}},
                                        {"literature", kLiteratureRatioSource}};
    const ResistanceRatio friction_free = root_like != po.results.end() ? resistance_ratio(*root_like, uniform_runs->runs) : ResistanceRatio{};
    section["ratio_to_cap_reaction_root_friction"] = {{"probe", root_like != po.results.end() ? root_like->variant.name : ""},
                                                      {"per_seed", friction_free.per_seed},
                                                      {"stats", to_json(friction_free.stats, friction_free.per_seed)}};
  }
  report["penetrometer"] = section;
  po.figure_data = section;
  return po;
}

// One report in the making: what was asked, the plans, and what each stage adds.
struct ReportCase {
  Ensemble ensemble;
  SceneDef scene;
};

struct ReportRun {
  const ReportOptions& o;
  std::vector<std::string> overrides;  // --quick's, then --set's
  CheckList checks;
  std::vector<ReportCase> cases;
  SceneDef uniform_scene;
  std::vector<fs::path> photos;
  json report;
  RendererPool pool;
  // Filled by the measuring stage.
  std::vector<RootCase> root_cases;
  std::vector<FigureRun> figure_runs;
  std::vector<RootAdvance> uniform_advances;
  const Ensemble* uniform_runs = nullptr;
  json pipeline_rows = json::array();
  std::vector<double> pipeline_diffs;
  std::size_t pipeline_runs = 0, pipeline_missed = 0;
  ProbeOutcome probes;

  ReportRun(const ReportOptions& options, std::vector<std::string> all_overrides)
      : o(options), overrides(std::move(all_overrides)), checks(options.skip_checks) {}
  int stage_count() const {
    return 4 + static_cast<int>(cases.size()) + (o.wants_penetrometer() ? 1 : 0) + (photos.empty() ? 0 : 1);
  }
};

// Plans first: a bad override, probe or photo folder is refused before anything is written.
void plan_report(ReportRun& r) {
  const ReportOptions& o = r.o;
  for (const auto& [name, path, wanted] : {std::tuple{"uniform", o.scene_uniform, o.wants_uniform()},
                                           std::tuple{"two_layer", o.scene_two_layer, o.wants_two_layer()}}) {
    if (!wanted) continue;
    std::vector<std::string> ov = r.overrides;
    if (std::string(name) == "two_layer") ov.insert(ov.end(), o.two_layer_overrides.begin(), o.two_layer_overrides.end());
    Ensemble e = plan_ensemble(name, path, o.seed_count(), ov, o.out);
    const SceneDef scene = load_scene(e.scene, e.plan.assignments(e.plan.runs.front()));
    r.cases.push_back({std::move(e), scene});
  }
  std::vector<SceneOverride> parsed;
  for (const auto& s : r.overrides) parsed.push_back(parse_override(s));
  r.uniform_scene = load_scene(o.scene_uniform, parsed);
  if (o.wants_penetrometer()) plan_probes(o, r.overrides, 700.0, 200.0);  // refuses a bad --probe-set now
  r.photos = o.photos.empty() ? std::vector<fs::path>{} : photo_files(o.photos);
  if (!o.photos.empty() && r.photos.empty())
    throw InputError("--photos: folder '" + o.photos + "' holds no .jpg, .png or .tif images, allowed a folder of root photographs");
}

// 1. The scenes as `rootdem check` sees them (shown, not a check: simulate enforces it), and the
//    box counter on an exact Koch curve.
void check_scenes_and_counter(ReportRun& r) {
  for (const ReportCase& c : r.cases) {
    const StabilityReport st = scene_stability(c.scene);
    r.report["scenes"][c.ensemble.name] = {{"path", c.ensemble.scene.string()}, {"fnv1a64", fnv_hex(c.ensemble.scene)},
                                           {"dt_s", c.scene.numerics.dt_s}, {"critical_dt_s", st.critical_dt_s},
                                           {"limiting_mode", describe_mode(st.limiting)}};
  }
  const an::BoxDimension koch = an::box_counting_dimension(an::koch_curve(kKochSizePx));
  Check c = within("koch_curve_dimension", CheckKind::validation,
                   "box-counting D of an exact Koch curve drawn at " + std::to_string(kKochSizePx) +
                       " px against its true log 4 / log 3 = 1.2619: the counter used for every root, against an "
                       "analytic reference (±0.02: the counter's measured error on exact fractals, analysis/README.md)",
                   koch.has_estimate ? std::optional<double>(koch.fractal_dimension) : std::nullopt, an::kKochDimension, 0.02);
  c.negative_control =
      "ReportChecks.KochCheckFailsOnOtherCurves (a straight line, D = 1, and the Sierpinski gasket, D = 1.585, must fail)";
  r.checks.add(std::move(c));
  r.report["koch_curve"] = {{"size_px", kKochSizePx}, {"fractal_dimension", koch.fractal_dimension},
                            {"ci95", {koch.ci95_low, koch.ci95_high}}, {"true_dimension", an::kKochDimension}};
}

// The two-layer case's meander reference is the uniform case's roots; a case not run is listed.
void complete_root_cases(ReportRun& r) {
  auto& rc = r.root_cases;
  const auto u = std::find_if(rc.begin(), rc.end(), [](const RootCase& c) { return c.name == "uniform"; });
  const auto t = std::find_if(rc.begin(), rc.end(), [](const RootCase& c) { return c.name == "two_layer"; });
  if (u != rc.end() && t != rc.end()) {
    std::vector<FigureRun> uniform_figures;
    for (const auto& f : r.figure_runs)
      if (f.case_name == "uniform") uniform_figures.push_back(f);
    const auto two = std::find_if(r.cases.begin(), r.cases.end(), [](const ReportCase& c) { return c.ensemble.name == "two_layer"; });
    attach_uniform_reference(*t, *u, uniform_figures, two->scene.root.initial_elements);
  }
  for (const char* name : {"uniform", "two_layer"})
    if (std::none_of(rc.begin(), rc.end(), [&](const RootCase& c) { return c.name == name; })) {
      RootCase absent;
      absent.name = name;
      absent.requested = false;
      absent.layered = std::string(name) == "two_layer";
      rc.push_back(absent);
    }
}

// 3. Every finished root measured from its final snapshot; calibrated quantities.
void measure_roots(ReportRun& r) {
  for (ReportCase& c : r.cases) {
    CaseOutcome m = measure_case(c.ensemble, c.scene, r.o.out, r.pool, r.report);
    add_calibrated_checks(r.checks, c.ensemble.name, true, c.scene.calibration, c.ensemble.runs);
    r.figure_runs.insert(r.figure_runs.end(), m.figures.begin(), m.figures.end());
    r.pipeline_diffs.insert(r.pipeline_diffs.end(), m.pipeline_differences.begin(), m.pipeline_differences.end());
    r.pipeline_runs += m.pipeline_runs;
    r.pipeline_missed += m.pipeline_missed;
    for (auto& row : m.pipeline_rows) r.pipeline_rows.push_back(row);
    if (c.ensemble.name == "uniform") {
      r.uniform_advances = m.advances;
      r.uniform_runs = &c.ensemble;
    }
    r.root_cases.push_back(std::move(m.checks));
  }
  complete_root_cases(r);
  add_root_checks(r.checks, r.root_cases);
}

// 4. The penetrometer study in the uniform scene's beds, at the roots' own speed and a little
//    deeper than the deepest root; the probes not run are listed as not requested.
void run_penetrometer_case(ReportRun& r, ReportProgress& progress) {
  const ReportOptions& o = r.o;
  if (o.wants_penetrometer()) {
    const double speed = (r.uniform_runs ? mean_tip_speed_mm_s(r.uniform_runs->runs) : std::nullopt)
                             .value_or(r.uniform_scene.penetrometer.speed_m_s * 1e3);
    double deepest = 0;
    for (const auto& a : r.uniform_advances) deepest = std::max(deepest, a.max_tip_depth_mm);
    const double max_depth = deepest > 0 ? 10.0 * std::ceil((deepest + kProbeBeyondRoot_mm) / 10.0) : 200.0;
    std::vector<ProbePlan> plans = plan_probes(o, r.overrides, speed, max_depth);
    progress.begin("penetrometer: " + std::to_string(plans.size()) + " probes × " + std::to_string(o.seed_count()) +
                   " beds at " + std::to_string(static_cast<int>(speed)) + " mm/s");
    for (ProbePlan& p : plans) run_ensemble(p.ensemble, {o.jobs, o.bed_cache, o.quiet});
    r.probes = penetrometer_study_outcome(plans, speed, max_depth, r.uniform_scene, r.uniform_runs, r.uniform_advances,
                                          r.checks, r.report);
  }
  if (o.wants_penetrometer() && o.probes.empty()) return;
  const std::string why_probe = o.wants_penetrometer() ? "probe not run (--probes)" : "penetrometer not run (--cases)";
  for (const ProbeVariant& v : penetrometer_study()) {
    if (o.wants_penetrometer() && std::find(o.probes.begin(), o.probes.end(), v.name) != o.probes.end()) continue;
    ProbeResult none;
    none.variant = v;
    r.checks.add(not_requested(probe_trend_check(none), why_probe));
  }
  if (!r.checks.find("penetrometer_stall_depth_prediction"))
    r.checks.add(not_requested(stall_prediction_check({}, 0, {}), o.wants_penetrometer() ? "root-like probe not run (--probes)"
                                                                                         : "penetrometer not run (--cases)"));
}

// 5. Consistency: the photo pipeline against the exact mask on every finished root's frame.
void check_photo_pipeline(ReportRun& r) {
  Check c = ci_within("photo_pipeline_vs_mask_dimension", CheckKind::consistency,
                      "D through the photo pipeline on each finished root's photo-like frame minus D of its exact "
                      "mask at the frame's scale; the 95 % CI of the mean difference (the pipelines' bias) must lie "
                      "within ±0.02 (the box counter's own error on exact curves); a frame where the photo "
                      "pipeline finds no root fails it",
                      mean_ci(r.pipeline_diffs), 0.0, 0.02);
  c.negative_control =
      "ReportChecks.PhotoPipelineCheckFailsOnAnotherRootsMask (each root's frame against another root's mask must fail)";
  c.details = {{"runs", r.pipeline_rows}, {"photo_pipeline_found_no_root", r.pipeline_missed}};
  if (r.pipeline_missed > 0) {
    c.skip = SkipKind::none;  // evaluated and failed: a root the pipeline cannot find
    c.skip_reason.clear();
    c.value = std::nullopt;
    c.ci95 = std::nullopt;
  }
  if (r.pipeline_runs == 0) c = not_requested(std::move(c), "no root case run");
  r.report["photo_pipeline_vs_mask"] = {{"runs", r.pipeline_rows}, {"differences", stats(r.pipeline_diffs)},
                                        {"photo_pipeline_found_no_root", r.pipeline_missed}};
  r.checks.add(std::move(c));
}

// The D table's simulated rows, with the paper's values beside ours.
json simulated_dimension_rows(const json& report) {
  json table = json::array();
  for (const char* name : {"uniform", "two_layer"}) {
    if (!report.contains("ensembles") || !report["ensembles"].contains(name)) continue;
    const json& st = report["ensembles"][name]["stats"];
    auto row = [&](const std::string& what, const json& s, std::optional<double> paper) {
      json r = s;
      r["what"] = what;
      r["source"] = "simulation";
      r["paper"] = paper ? json(*paper) : json(nullptr);
      table.push_back(r);
    };
    if (std::string(name) == "uniform") {
      row("uniform soil, whole root", st["fractal_dimension"], kPaperUniformD);
    } else {
      row("two-layer soil, top portion", st["fractal_dimension_top"], kPaperTopD);
      row("two-layer soil, bottom portion", st["fractal_dimension_bottom"], kPaperBottomD);
      row("two-layer soil, whole root", st["fractal_dimension"], kPaperWholeD);
    }
    row(std::string(name) + ": straight counterpart (same length, same pipeline)", st["straight_counterpart_dimension"], std::nullopt);
    row(std::string(name) + ": root minus straight counterpart, paired", st["dimension_minus_line"], std::nullopt);
  }
  return table;
}

// 6. Photographs, through the same analysis; the D table.
void analyse_photos(ReportRun& r, ReportProgress& progress) {
  json photo_rows = json::array();
  json dimension_table = simulated_dimension_rows(r.report);
  dimension_table.push_back(dimension_row("soybean experiment (paper)", "paper", {}, kPaperExperimentD));
  if (!r.photos.empty()) {
    progress.begin("analysing " + std::to_string(r.photos.size()) + " photographs");
    fs::create_directories(r.o.out / "photos");
    for (const fs::path& p : r.photos) {
      std::optional<fs::path> trace;
      if (fs::path t = fs::path(p).replace_extension(".rsml"); fs::is_regular_file(t)) trace = t;
      const an::Analysis a = an::analyze_image(p, an::AnalysisOptions{}, trace);
      an::write_measurement_json(r.o.out / "photos" / (p.stem().string() + ".json"), a.measurement);
      json row = measurement_summary(a.measurement);
      row["image"] = p.filename().string();
      if (a.measurement.trace && a.measurement.trace->box.has_estimate)
        row["trace_fractal_dimension"] = a.measurement.trace->box.fractal_dimension;
      photo_rows.push_back(row);
      std::vector<double> d;
      if (a.measurement.box.has_estimate) d.push_back(a.measurement.box.fractal_dimension);
      json t = dimension_row("photograph " + p.filename().string(), "photo", d, std::nullopt);
      if (a.measurement.box.has_estimate) t["ci95"] = {a.measurement.box.ci95_low, a.measurement.box.ci95_high};
      dimension_table.push_back(t);
    }
  }
  r.report["photos"] = photo_rows;
  r.report["dimension_table"] = dimension_table;
}

// The penetrometer's figure goes beside Fig. 10 (the cap reaction), which it is the reference for.
json with_penetrometer_figure(const json& figures, const json& penetrometer_figures) {
  json with = json::array();
  bool placed = false;
  for (const auto& f : figures) {
    with.push_back(f);
    if (f.value("file", "") == "figures/fig10_cap_reaction.png")
      for (const auto& p : penetrometer_figures) with.push_back(p), placed = true;
  }
  if (!placed)
    for (const auto& p : penetrometer_figures) with.push_back(p);
  return with;
}

// 7. Figures, drawn by matplotlib from the data written beside them.
json draw_figures(ReportRun& r) {
  const auto& runs = r.figure_runs;
  json figures = write_report_figures(runs, r.o.out);
  if (r.o.wants_penetrometer())
    figures = with_penetrometer_figure(figures, write_penetrometer_figure(r.probes.figure_data, runs, r.o.out));
  // Force chains at the tip and the cap's chain load, from the first uniform run (workflow/force_figures.hpp).
  const auto u = std::find_if(runs.begin(), runs.end(), [](const FigureRun& f) { return f.case_name == "uniform"; });
  if (u != runs.end())
    for (auto& f : write_force_figures(u->dir, "uniform soil, seed " + std::to_string(u->seed), r.o.out)) figures.push_back(f);
  const FigureRun* run = u != runs.end() ? &*u : runs.empty() ? nullptr : &runs.front();
  if (!r.photos.empty() && run) {
    const fs::path photo = comparison_photo(r.photos);
    r.report["side_by_side"] = write_side_by_side(run->dir, photo, r.o.out / "figures", "side_by_side", r.pool);
    figures.push_back({{"file", "figures/side_by_side.png"},
                       {"caption", "Simulated root (" + run->case_name + ", seed " + std::to_string(run->seed) +
                                       ", final frame through the photo pipeline) beside the photograph " +
                                       photo.filename().string() + ": skeleton overlays, D ± 95 % CI and length."}});
  }
  return figures;
}

// 8. Studies written by `rootdem study`, embedded as found; the verdict; the files.
ReportVerdict write_report_files(ReportRun& r, ReportProgress& progress) {
  const ReportOptions& o = r.o;
  json& report = r.report;
  if (!o.studies.empty()) report["studies"] = gather_studies(o.studies, o.out);
  const ReportVerdict verdict = r.checks.verdict();
  report["checks"] = r.checks.to_json();
  report["checks_passed"] = r.checks.passed();
  report["checks_failed"] = r.checks.failed();
  report["checks_skipped"] = r.checks.skipped();
  report["checks_inconclusive"] = r.checks.inconclusive();
  report["checks_evaluated"] = r.checks.evaluated();
  report["calibrated_shown"] = r.checks.calibrated();
  report["verdict"] = to_string(verdict);
  report["summary"] = r.checks.summary_line();
  report["exit_status"] = exit_status(verdict);
  report["stages"] = progress.stage_times();
  report["total_wall_time_s"] = progress.elapsed_s();
  report["provenance"] = report_provenance(r.pool.gl_description());
  report["provenance"]["command"] = {{"quick", o.quick}, {"cases", o.cases}, {"seeds", o.seed_count()},
                                     {"photos", o.photos}, {"studies", o.studies}};
  write_file_atomic(o.out / "report.json", report.dump(2) + "\n");
  write_file_atomic(o.out / "report.html", report_html(report));
  return verdict;
}

// One line per check on stderr: its outcome, kind, name and value (or why it was not evaluated).
void print_checks(const CheckList& checks) {
  for (const Check& c : checks.checks()) {
    const auto p = c.passed();
    const char* tag = c.skip == SkipKind::inconclusive ? "INCONC"
                      : c.skipped()                    ? "skip"
                      : c.kind == CheckKind::calibrated ? "calib"
                      : *p                              ? "pass"
                                                        : "FAIL";
    std::string what;
    if (c.skipped()) what = c.skip_reason;
    else if (c.ci95) what = std::to_string(c.value.value_or(NAN)) + " [" + std::to_string((*c.ci95)[0]) + ", " + std::to_string((*c.ci95)[1]) + "]";
    else what = c.value ? std::to_string(*c.value) : "not measured";
    std::fprintf(stderr, "  %-6s %-12s %-48s %s\n", tag, to_string(c.kind), c.name.c_str(), what.c_str());
  }
}

}  // namespace

ReportOutcome run_report(ReportOptions o) {
  resolve_report_options(o);
  remove_stale_temps(o.out, true);  // what a killed report left half-written
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  std::vector<std::string> overrides = o.quick ? quick_overrides() : std::vector<std::string>{};
  overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
  ReportRun r(o, std::move(overrides));
  plan_report(r);

  ReportProgress progress(o.quiet, r.stage_count());
  fs::create_directories(o.out / "figures");
  fs::create_directories(o.out / "data");
  r.report["generated_utc"] = utc_now();
  r.report["quick"] = o.quick;
  r.report["cases"] = o.cases;
  r.report["seeds"] = o.seed_count();
  r.report["overrides"] = r.overrides;

  progress.begin("scenes and the box counter on a Koch curve");
  check_scenes_and_counter(r);
  // 2. The root ensembles, through the sweep runner (finished runs are reused).
  for (ReportCase& c : r.cases) {
    progress.begin(c.ensemble.name + " ensemble: " + std::to_string(c.ensemble.runs.size()) + " runs of " +
                   c.ensemble.scene.filename().string());
    run_ensemble(c.ensemble, {o.jobs, o.bed_cache, o.quiet});
  }
  progress.begin("measuring the simulated roots");
  measure_roots(r);
  run_penetrometer_case(r, progress);
  check_photo_pipeline(r);
  analyse_photos(r, progress);
  progress.begin(o.figures ? "drawing the figures" : "figures left out (--no-figures)");
  r.report["figures"] = o.figures ? draw_figures(r) : json::array();
  progress.begin("writing report.json and report.html");
  const ReportVerdict verdict = write_report_files(r, progress);
  if (!o.quiet) {
    print_checks(r.checks);
    std::fprintf(stderr, "[report] %.0f s\n", progress.elapsed_s());
  }
  return {verdict, r.checks.summary_line()};
}

}  // namespace rootdem::workflow
