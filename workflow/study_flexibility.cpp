#include "workflow/study_flexibility.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include "common/json.hpp"
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/plot_runner.hpp"
#include "common/program_paths.hpp"
#include "sim/scene_toml.hpp"
#include "workflow/ensemble_stats.hpp"
#include "workflow/not_a_number.hpp"
#include "workflow/run_summary.hpp"
#include "workflow/scene_stability.hpp"
#include "workflow/sweep_plan.hpp"
#include "workflow/sweep_runner.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

using Overrides = SceneOverrides;
// The paper's uniform scene on a strip of its bed (the paper bed would take hours for 35 runs): the
// same laws, constants, sizes and root model, a 60 mm wide box of 3,000 disks (about 86 mm deep),
// N0 20 mm under the surface, 0.05 s of growth. The bond shear spring is off, so EI is the only
// resistance to bending (eq. (3)'s shear spring between non-rotating elements adds a lab-frame
// orientation stiffness k_s·L² per bond, experiments/coiling).
struct Scale {
  int seeds;
  std::vector<double> ei;
  Overrides base;
};

Scale scale_of(bool quick) {
  if (quick)
    // Four points: the exponential fit has three parameters and needs one degree of freedom for its CI.
    return {2,
            {1e-9, 1e-8, 1e-7, 1e-6},
            {{"soil.count", "600"}, {"box.width_mm", "20.0"}, {"box.height_mm", "70.0"},
             {"box.generation_height_mm", "125.0"}, {"consolidation.duration_s", "0.22"}, {"root.n0_x_mm", "10.0"},
             {"root.n0_y_mm", "42.0"}, {"growth.duration_s", "0.03"}, {"output.times_s", "[0.0, 0.03]"},
             {"output.checkpoint_every_s", "0.03"}, {"contacts.root_root.ks_N_m", "0.0"}, {"sleeping.enabled", "false"}}};
  return {5,
          {1e-10, 1e-9, 1e-8, 3e-8, 1e-7, 3e-7, 1e-6, 3e-6},
          {{"soil.count", "3000"}, {"box.width_mm", "60.0"}, {"box.height_mm", "100.0"},
           {"box.generation_height_mm", "200.0"}, {"consolidation.duration_s", "0.5"}, {"root.n0_x_mm", "30.0"},
           {"root.n0_y_mm", "66.0"}, {"growth.duration_s", "0.05"}, {"output.times_s", "[0.0, 0.05]"},
           {"output.checkpoint_every_s", "0.05"}, {"contacts.root_root.ks_N_m", "0.0"}, {"sleeping.enabled", "false"}}};
}

std::vector<SceneOverride> as_overrides(const Overrides& o) {
  std::vector<SceneOverride> v;
  for (const auto& [k, x] : o) v.push_back({k, x});
  return v;
}

struct RunResult {
  bool ok = false;
  double tip_force_N = kNaN, tortuosity = kNaN, fractal_dimension = kNaN, tip_depth_mm = kNaN, length_mm = kNaN;
  double max_stiffness_fraction = kNaN, spring_mean_N = kNaN;
  std::string id, status;
};

RunResult read_run(const fs::path& dir, const std::string& id) {
  RunResult r;
  r.id = id;
  const auto summary = read_summary(dir);
  if (!summary) return r;
  const nlohmann::json& j = *summary;
  r.status = j.value("status", "");
  r.ok = is_finished(r.status);
  auto get = [&](const char* k) { return j.contains(k) && j[k].is_number() ? j[k].get<double>() : kNaN; };
  r.tip_force_N = get("cap_reaction_mean_N");
  r.tortuosity = get("tortuosity");
  r.fractal_dimension = get("fractal_dimension");
  r.tip_depth_mm = get("tip_depth_mm");
  r.length_mm = get("root_length_mm");
  r.spring_mean_N = get("spring_mean_force_N");
  const double ext = get("spring_extending_time_s"), at_max = get("spring_at_max_stiffness_time_s");
  r.max_stiffness_fraction = ext > 0 ? at_max / ext : 0.0;
  return r;
}

struct Point {
  double ei = 0, eta = 0, growth_dt_s = 0;
  std::vector<RunResult> runs;
};

std::vector<double> column(const Point& p, double RunResult::*field) {
  std::vector<double> v;
  for (const auto& r : p.runs)
    if (r.ok && std::isfinite(r.*field)) v.push_back(r.*field);
  return v;
}

// One EI point: its sweep (growth step kept within 80 % of the predicted limit), its runs read back.
Point run_point(double ei, double kn, double mean_d, const Scale& sc, const fs::path& scene_path, const StudyOptions& o) {
  Point p;
  p.ei = ei;
  p.eta = dimensionless_flexibility(kn, mean_d, ei);
  Overrides set = sc.base;
  set.push_back({"root.bending_stiffness_N_m2", toml_float(ei)});
  // A stiff root's bending zigzag may need a finer growth step: 80 % of the predicted limit.
  SceneDef s = load_scene(scene_path, as_overrides(set));
  const StabilityReport st = scene_stability(s);
  p.growth_dt_s = std::min(s.numerics.growth_step_s(), 0.8 * st.critical_dt_s);
  if (p.growth_dt_s < s.numerics.growth_step_s()) set.push_back({"numerics.growth_dt_s", toml_float(p.growth_dt_s)});
  char name[32];
  std::snprintf(name, sizeof name, "ei_%.0e", ei);
  const fs::path file = o.out / "sweeps" / (std::string(name) + ".toml");
  write_sweep_file(file, {std::string("flexibility study, point \"") + name + "\": the paper's uniform scene on a strip of its bed",
                          name, scene_path, sc.seeds, std::map<std::string, std::string>(set.begin(), set.end())});
  const SweepPlan plan = load_sweep(file);
  SweepOptions so;
  so.out = o.out / "runs" / name;
  so.jobs = 1;
  so.render = false;
  so.bed_cache_dir = o.bed_cache_dir;
  so.quiet = true;
  const SweepOutcome out = run_sweep(plan, so);
  for (const auto& run : plan.runs) p.runs.push_back(read_run(so.out / "runs" / run.id, run.id));
  std::fprintf(stderr, "[flexibility] EI %-8.1e eta %-9.3g %zu/%zu runs ok\n", ei, p.eta, out.done + out.skipped, out.total);
  return p;
}

// Per point the ensemble means with 95 % CIs (JSON and the two CSVs), and what the fits take.
struct PointTables {
  nlohmann::json points = nlohmann::json::array();
  std::ostringstream points_csv, runs_csv;
  std::vector<double> eta, force, force_se;
  double worst_max_fraction = 0, highest_force = 0;
};

void tabulate_points(const std::vector<Point>& points, PointTables& t) {
  t.points_csv << "bending_stiffness_N_m2,flexibility,growth_dt_s,runs_ok,tip_force_N,tip_force_ci95_low,tip_force_ci95_high,"
                  "tortuosity,tortuosity_ci95_low,tortuosity_ci95_high,fractal_dimension,fractal_dimension_ci95_low,"
                  "fractal_dimension_ci95_high,spring_at_max_fraction\n";
  t.runs_csv << "bending_stiffness_N_m2,flexibility,run,status,tip_force_N,tortuosity,fractal_dimension,tip_depth_mm,"
                "root_length_mm,spring_mean_force_N,spring_at_max_fraction\n";
  for (const auto& p : points) {
    const auto f = column(p, &RunResult::tip_force_N), tq = column(p, &RunResult::tortuosity),
               d = column(p, &RunResult::fractal_dimension), mx = column(p, &RunResult::max_stiffness_fraction);
    const MeanCi mf = mean_ci(f), mt = mean_ci(tq), md = mean_ci(d), mm = mean_ci(mx);
    if (mf.n >= 2 && mf.mean > 0) {
      t.eta.push_back(p.eta);
      t.force.push_back(mf.mean);
      t.force_se.push_back(std::max(mf.sd / std::sqrt(double(mf.n)), 1e-6 * mf.mean));
    }
    t.worst_max_fraction = std::max(t.worst_max_fraction, mm.n ? mm.mean : 0.0);
    for (double x : f) t.highest_force = std::max(t.highest_force, x);
    auto ci = [](const MeanCi& m, int side) { return m.ci95_half ? m.mean + side * *m.ci95_half : kNaN; };
    t.points_csv << toml_float(p.ei) << ',' << toml_float(p.eta) << ',' << toml_float(p.growth_dt_s) << ',' << mf.n
                 << ',' << toml_float(mf.mean) << ',' << toml_float(ci(mf, -1)) << ',' << toml_float(ci(mf, 1)) << ','
                 << toml_float(mt.mean) << ',' << toml_float(ci(mt, -1)) << ',' << toml_float(ci(mt, 1)) << ','
                 << toml_float(md.mean) << ',' << toml_float(ci(md, -1)) << ',' << toml_float(ci(md, 1)) << ','
                 << toml_float(mm.n ? mm.mean : kNaN) << '\n';
    for (const auto& r : p.runs)
      t.runs_csv << toml_float(p.ei) << ',' << toml_float(p.eta) << ',' << r.id << ',' << r.status << ','
                 << toml_float(r.tip_force_N) << ',' << toml_float(r.tortuosity) << ','
                 << toml_float(r.fractal_dimension) << ',' << toml_float(r.tip_depth_mm) << ','
                 << toml_float(r.length_mm) << ',' << toml_float(r.spring_mean_N) << ','
                 << toml_float(r.max_stiffness_fraction) << '\n';
    t.points.push_back({{"bending_stiffness_N_m2", p.ei},
                        {"flexibility", p.eta},
                        {"growth_dt_s", p.growth_dt_s},
                        {"tip_force_N", to_json(mf, f)},
                        {"tortuosity", to_json(mt, tq)},
                        {"fractal_dimension", to_json(md, d)},
                        {"spring_at_max_stiffness_fraction", to_json(mm, mx)}});
  }
}

nlohmann::json exponential_fit_json(const ExponentialFit& fit, double kn, double mean_d) {
  return {{"model", "tip_force = F_flexible + (F_stiff - F_flexible) exp(-eta / eta_c), weighted least squares"},
          {"ok", fit.ok},
          {"F_stiff_N", finite_or_null(fit.f_stiff)},
          {"F_stiff_ci95_N", {finite_or_null(fit.f_stiff_low), finite_or_null(fit.f_stiff_high)}},
          {"F_flexible_N", finite_or_null(fit.f_flexible)},
          {"F_flexible_ci95_N", {finite_or_null(fit.f_flexible_low), finite_or_null(fit.f_flexible_high)}},
          {"eta_c", finite_or_null(fit.eta_c)},
          {"eta_c_ci95", {finite_or_null(fit.eta_c_low), finite_or_null(fit.eta_c_high)}},
          {"EI_c_N_m2", finite_or_null(kn * mean_d * mean_d * mean_d / fit.eta_c)},
          {"r_squared", finite_or_null(fit.r_squared)}};
}

}  // namespace

void run_flexibility_study(const StudyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(o.out / "sweeps");
  const Scale sc = scale_of(o.quick);
  const fs::path scene_path = scene_dir() / "paper_uniform.toml";
  if (!fs::exists(scene_path)) throw InputError(scene_path.string() + ": base scene not found (set ROOTDEM_SCENE_DIR)");
  const SceneDef base = load_scene(scene_path, as_overrides(sc.base));
  double mean_d = 0;
  for (double r : base.soil.radii_m) mean_d += 2 * r / double(base.soil.radii_m.size());
  const double kn = base.contacts.root_soil.kn_N_m;
  const auto& rt = base.root;
  const double max_drive_N = rt.max_virtual_spring_kn_N_m * (rt.spring_natural_length_m - rt.precompressed_length_m);

  std::vector<Point> points;
  for (const double ei : sc.ei) points.push_back(run_point(ei, kn, mean_d, sc, scene_path, o));
  PointTables t;
  tabulate_points(points, t);
  const ExponentialFit fit = fit_exponential(t.eta, t.force, t.force_se);
  const PowerLawFit power = fit_power_law(t.eta, t.force, t.force_se);
  // The drive limits the tip force when the spring spends a tenth of its extension at its maximum
  // stiffness, or when a run's mean tip force comes within a fifth of the largest push.
  const bool drive_limits = t.worst_max_fraction > 0.1 || t.highest_force > 0.8 * max_drive_N;

  nlohmann::json out = study_record("flexibility", o.quick, "seeds_per_point", sc.seeds, scene_path, sc.base);
  out["flexibility_definition"] =
      "eta = k_n d^3 / EI: k_n the root-soil normal spring (Table 1 K_nrs), d the mean grain diameter, EI the root's "
      "bending stiffness";
  out["contact_kn_N_m"] = kn;
  out["mean_grain_diameter_m"] = mean_d;
  out["tip_force_definition"] = "time mean of the soil's reaction on the cap along the elongation direction (cap_reaction_mean_N)";
  out["points"] = t.points;
  out["exponential_fit"] = exponential_fit_json(fit, kn, mean_d);
  out["power_law_fit"] = {{"model", "tip_force = C eta^b"},
                          {"ok", power.ok},
                          {"exponent", finite_or_null(power.exponent)},
                          {"r_squared", finite_or_null(power.r_squared)}};
  out["drive"] = {{"max_push_N", max_drive_N},
                  {"largest_run_mean_tip_force_N", t.highest_force},
                  {"largest_point_mean_fraction_at_max_stiffness", t.worst_max_fraction},
                  {"limits_the_force", drive_limits}};
  write_file_atomic(o.out / "flexibility_points.csv", t.points_csv.str());
  write_file_atomic(o.out / "flexibility_runs.csv", t.runs_csv.str());
  write_file_atomic(o.out / "flexibility.json", out.dump(2) + "\n");
  run_plot_script("study_flexibility.py", {(o.out / "flexibility.json").string(), (o.out / "flexibility.png").string()});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out["wall_time_s"] = wall;
  write_file_atomic(o.out / "flexibility.json", out.dump(2) + "\n");
  std::printf("flexibility: tip force = %.3g + (%.3g − %.3g) N × exp(−η / %.3g) (95 %% CI of η_c %.3g–%.3g, R² %.2f); "
              "power law exponent %.2f (R² %.2f); the drive %s the force (max push %.2f N); %.0f s\n",
              fit.f_flexible, fit.f_stiff, fit.f_flexible, fit.eta_c, fit.eta_c_low, fit.eta_c_high, fit.r_squared,
              power.exponent, power.r_squared, drive_limits ? "limits" : "does not limit", max_drive_N, wall);
}

}  // namespace rootdem::workflow
