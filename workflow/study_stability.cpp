#include "workflow/study_stability.hpp"

#include <chrono>
#include <cstdio>
#include "common/json.hpp"
#include <sstream>

#include "workflow/blowup_probe.hpp"
#include "workflow/scene_stability.hpp"
#include "workflow/study_degradation.hpp"
#include "common/atomic_file.hpp"
#include "common/plot_runner.hpp"
#include "sim/scene.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

struct Variant {
  const char* name;
  DampingRule damping;
  Integrator integrator;
  bool undamped;  // every dashpot of Table 1 set to zero (table rule): the pure spring limit
};

// The shipped default is the first entry.
const Variant kVariants[] = {
    {"pair_critical", DampingRule::PairCritical, Integrator::Leapfrog, false},
    {"table", DampingRule::Table, Integrator::Leapfrog, false},
    {"lighter_mass", DampingRule::LighterMass, Integrator::Leapfrog, false},
    {"undamped", DampingRule::Table, Integrator::Leapfrog, true},
    {"pair_critical_verlet", DampingRule::PairCritical, Integrator::VerletPredicted, false},
    {"table_verlet", DampingRule::Table, Integrator::VerletPredicted, false},
};

// The study bed: the paper's contact laws, Table 1 constants and three sizes (1.0/0.5/0.3 mm, wall
// K = 3000 N/m) in a narrow box, dropped from rest so every contact kind is hit hard once and then
// loaded statically. No root: the soil's contacts set the scene's critical step.
struct BedSpec {
  std::uint32_t count;
  double width_mm, generation_height_mm, duration_s, rel_tol;
};
BedSpec bed_spec(bool quick) { return quick ? BedSpec{300, 20, 70, 0.12, 0.04} : BedSpec{800, 30, 110, 0.2, 0.015}; }

SceneDef stability_bed(const BedSpec& b) {
  SceneDef s = default_scene();
  s.name = "stability_bed";
  s.source = "study stability bed";
  s.root.enabled = false;
  s.soil.count = b.count;
  s.box.width_m = b.width_mm * 1e-3;
  s.box.generation_height_m = b.generation_height_mm * 1e-3;
  s.box.height_m = s.box.generation_height_m;
  s.sleep.enabled = false;
  // A few hundred disks: one thread is fastest and leaves a core free. Set on the scene, so each
  // world uses one thread without touching the process's OpenMP setting.
  s.numerics.threads = 1;
  return s;
}

SceneDef apply(SceneDef s, const Variant& v) {
  s.contacts.damping = v.damping;
  s.numerics.integrator = v.integrator;
  if (v.undamped)
    for (ContactParams* c : {&s.contacts.soil_soil, &s.contacts.wall_soil, &s.contacts.root_soil, &s.contacts.root_root})
      c->cn_Ns_m = c->cs_Ns_m = 0;
  return s;
}

std::vector<double> scan_grid(double predicted) {
  // Relative to the predicted single-contact limit: well inside, across the edge, well past it.
  std::vector<double> g;
  for (double f : {0.3, 0.5, 0.7, 0.85, 1.0, 1.15, 1.35, 1.6, 2.0, 2.6, 3.5}) g.push_back(f * predicted);
  return g;
}

std::string with_4_digits(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// One variant's blow-up step, measured by bisection and, when the smallest scanned step already
// trips, by halving further down; its rows appended to the two CSVs.
nlohmann::json probe_variant(const SceneDef& bed, const Variant& v, const BedSpec& spec, std::ostringstream& csv,
                             std::ostringstream& samples) {
  const SceneDef scene = apply(bed, v);
  const StabilityReport pred = scene_stability(scene);
  std::fprintf(stderr, "[stability] %-22s predicted %.3g s (packed %.3g s) ...", v.name, pred.critical_dt_s,
               pred.packed_dt_s);
  std::fflush(stderr);
  std::vector<double> grid = scan_grid(pred.critical_dt_s);
  BlowupSearch s = find_blowup_dt(scene, grid, spec.duration_s, spec.rel_tol);
  // Tripped already at the smallest scanned step: look further down by halves.
  for (int k = 0; s.stable_dt_s == 0 && s.blowup_dt_s > 0 && k < 4; ++k) {
    std::vector<double> lower{s.blowup_dt_s / 4, s.blowup_dt_s / 2, s.blowup_dt_s};
    BlowupSearch d = find_blowup_dt(scene, lower, spec.duration_s, spec.rel_tol);
    d.samples.insert(d.samples.begin(), s.samples.begin(), s.samples.end());
    d.wall_time_s += s.wall_time_s;
    s = d;
  }
  std::fprintf(stderr, " blow-up at %.3g s (%zu probes, %.1f s)\n", s.blowup_dt_s, s.samples.size(), s.wall_time_s);
  const double ratio = s.blowup_dt_s > 0 ? s.blowup_dt_s / pred.critical_dt_s : 0.0;
  csv << v.name << ',' << damping_name(v.damping) << ',' << integrator_name(v.integrator) << ','
      << with_4_digits(pred.critical_dt_s) << ',' << with_4_digits(pred.packed_dt_s) << ','
      << with_4_digits(s.stable_dt_s) << ',' << with_4_digits(s.blowup_dt_s) << ',' << with_4_digits(ratio) << ','
      << s.samples.size() << ',' << with_4_digits(s.wall_time_s) << '\n';
  for (const auto& p : s.samples)
    samples << v.name << ',' << with_4_digits(p.dt_s) << ',' << with_4_digits(p.dt_s / pred.critical_dt_s) << ','
            << (p.tripped ? 1 : 0) << ',' << p.steps << ',' << with_4_digits(p.wall_time_s) << '\n';
  return {{"variant", v.name},
          {"damping", damping_name(v.damping)},
          {"integrator", integrator_name(v.integrator)},
          {"undamped", v.undamped},
          {"predicted_critical_dt_s", pred.critical_dt_s},
          {"predicted_packed_dt_s", pred.packed_dt_s},
          {"limiting_mode", describe_mode(pred.limiting)},
          {"limiting_packed_mode", describe_mode(pred.limiting_packed)},
          {"measured_stable_dt_s", s.stable_dt_s},
          {"measured_blowup_dt_s", s.blowup_dt_s},
          {"measured_over_predicted", ratio},
          {"probes", s.samples.size()},
                   {"wall_time_s", s.wall_time_s}};
}

// The study's record head: the bed, the shipped step, the default variant's figures.
nlohmann::json stability_record(const StudyOptions& o, const BedSpec& spec, const SceneDef& bed, double shipped_dt,
                                const nlohmann::json& def) {
  nlohmann::json out;
  out["study"] = "stability";
  out["quick"] = o.quick;
  out["bed"] = {{"soil_count", spec.count},
                {"radii_mm", {1.0, 0.5, 0.3}},
                {"width_mm", spec.width_mm},
                {"generation_height_mm", spec.generation_height_mm},
                {"drop_duration_s", spec.duration_s},
                {"bisection_relative_tolerance", spec.rel_tol},
                {"wall_kn_N_m", bed.contacts.wall_soil.kn_N_m},
                {"guard_overlap_fraction", bed.numerics.guard_overlap_fraction},
                {"guard_energy_tolerance", bed.numerics.guard_energy_tolerance}};
  out["default_variant"] = kVariants[0].name;
  out["shipped_dt_s"] = shipped_dt;
  out["predicted_critical_dt_s"] = def["predicted_critical_dt_s"];
  out["predicted_packed_dt_s"] = def["predicted_packed_dt_s"];
  out["measured_blowup_dt_s"] = def["measured_blowup_dt_s"];
  out["measured_stable_dt_s"] = def["measured_stable_dt_s"];
  out["shipped_dt_margin"] = def["measured_blowup_dt_s"].get<double>() / shipped_dt;
  return out;
}

}  // namespace

void run_stability_study(const StudyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(o.out);
  const BedSpec spec = bed_spec(o.quick);
  const SceneDef bed = stability_bed(spec);
  const double shipped_dt = default_scene().numerics.dt_s;

  nlohmann::json variants = nlohmann::json::array();
  std::ostringstream csv, samples;
  csv << "variant,damping,integrator,predicted_critical_dt_s,predicted_packed_dt_s,measured_stable_dt_s,"
         "measured_blowup_dt_s,measured_over_predicted,probes,wall_time_s\n";
  samples << "variant,dt_s,dt_over_predicted,tripped,steps,wall_time_s\n";
  for (const Variant& v : kVariants) variants.push_back(probe_variant(bed, v, spec, csv, samples));
  const nlohmann::json def = variants.front();
  write_file_atomic(o.out / "stability.csv", csv.str());
  write_file_atomic(o.out / "stability_probes.csv", samples.str());
  run_plot_script("study_stability.py", {(o.out / "stability.csv").string(), (o.out / "stability_probes.csv").string(),
                                         (o.out / "stability_dt_measured_vs_predicted.png").string(),
                                         (o.out / "stability_dt_sweep.png").string(), with_4_digits(shipped_dt)});

  const auto t_sim = std::chrono::steady_clock::now();
  const nlohmann::json degradation = run_degradation_study(o.out, o.quick);

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json out = stability_record(o, spec, bed, shipped_dt, def);
  out["variants"] = variants;
  out["analysis_degradation"] = degradation;
  out["wall_time_s"] = wall;
  out["wall_time_dt_part_s"] = std::chrono::duration<double>(t_sim - t0).count();
  nlohmann::json head = nlohmann::json::array();
  head.push_back({{"label", "shipped dt (s)"}, {"value", shipped_dt}});
  for (const auto& v : variants) {
    head.push_back({{"label", v["variant"].get<std::string>() + ": predicted / measured blow-up dt (s)"},
                    {"value", with_4_digits(v["predicted_critical_dt_s"].get<double>()) + " / " +
                                  with_4_digits(v["measured_blowup_dt_s"].get<double>())}});
  }
  for (const auto& h : degradation.value("headline", nlohmann::json::array())) head.push_back(h);
  out["headline"] = head;
  write_file_atomic(o.out / "stability.json", out.dump(2) + "\n");
  std::printf("stability: default %s predicted %.3g s, measured blow-up %.3g s (shipped dt %.3g s); %.0f s\n",
              kVariants[0].name, def["predicted_critical_dt_s"].get<double>(),
              def["measured_blowup_dt_s"].get<double>(), shipped_dt, wall);
}

}  // namespace rootdem::workflow
