#include "workflow/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include "common/json.hpp"
#include <omp.h>

#include "workflow/root_geometry.hpp"
#include "workflow/root_measure.hpp"
#include "common/atomic_file.hpp"
#include "common/program_paths.hpp"

namespace rootdem::workflow {

RunStatus finished_status(const Simulation& sim) { return {sim.root().stalled() ? "stalled" : "ok", ""}; }

bool is_finished(const std::string& status) { return status == "ok" || status == "stalled"; }

std::optional<nlohmann::json> read_summary(const std::filesystem::path& run_dir) {
  std::ifstream in(run_dir / "summary.json");
  if (!in) return std::nullopt;
  try {
    nlohmann::json j;
    in >> j;
    return j;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

void write_summary(const std::filesystem::path& run_dir, const Simulation& sim, const StabilityReport& stability,
                   RunFrames& frames, const RunStatus& status, std::chrono::steady_clock::duration wall) {
  const SceneDef& scene = sim.scene();
  const Snapshot snap = sim.snapshot();
  nlohmann::json j;
  j["status"] = status.status;
  if (!status.message.empty()) j["message"] = status.message;
  j["scene"] = scene.name;
  j["seed"] = scene.seed;
  j["rootdem_version"] = rootdem_version();
  j["rootdem_commit"] = rootdem_git_commit();
  j["t_sim_s"] = sim.growth_time_s();
  j["t_exp_h"] = snap.t_exp_h;
  const auto& rows = sim.timeseries();
  if (!rows.empty() && sim.phase() == Phase::Done) {
    j["root_length_mm"] = finite_or_null(rows.back().root_length_mm);
    j["tip_depth_mm"] = finite_or_null(rows.back().tip_depth_mm);
    j["tip_x_mm"] = finite_or_null(rows.back().tip_x_mm);
    j["elements"] = rows.back().elements;
  } else {
    j["root_length_mm"] = nullptr;
    j["tip_depth_mm"] = nullptr;
  }
  const RootGeometry geo = root_geometry(snap);
  j["tortuosity"] = finite_or_null(geo.tortuosity);
  if (snap.interface_y_mm) {
    j["tortuosity_top"] = finite_or_null(geo.tortuosity_top);
    j["tortuosity_bottom"] = finite_or_null(geo.tortuosity_bottom);
    j["interface_depth_mm"] = snap.surface_y_mm - *snap.interface_y_mm;
  }
  j["lateral_deviation_mm"] = finite_or_null(geo.lateral_deviation_mm);
  if (snap.interface_y_mm) {
    j["lateral_deviation_top_mm"] = finite_or_null(geo.lateral_deviation_top_mm);
    j["lateral_deviation_bottom_mm"] = finite_or_null(geo.lateral_deviation_bottom_mm);
  }
  j["cap_reaction_depth_slope_N_per_mm"] = finite_or_null(cap_reaction_depth_slope(rows));
  j["cap_reaction_mean_N"] = finite_or_null(cap_reaction_mean(rows));
  j["stiffenings"] = sim.root().stiffenings();
  j["elements_completed"] = sim.root().elements_completed();
  j["min_bond_length_ratio"] = sim.root().min_bond_length_ratio();
  j["spring_extending_time_s"] = sim.root().extending_time_s();
  j["spring_at_max_stiffness_time_s"] = sim.root().max_stiffness_time_s();
  j["spring_mean_force_N"] = sim.root().mean_spring_force_N();
  j["mean_element_time_s"] = sim.root().elements_completed() ? nlohmann::json(sim.root().mean_element_time_s())
                                                              : nlohmann::json(nullptr);
  if (!rows.empty()) {
    double heave = 0, min_depth = rows.front().tip_depth_mm;
    for (const auto& r : rows) {
      heave = std::max(heave, r.surface_heave_mm);
      min_depth = std::min(min_depth, r.tip_depth_mm);
    }
    j["surface_heave_mm"] = finite_or_null(rows.back().surface_heave_mm);
    j["max_surface_heave_mm"] = finite_or_null(heave);
    j["min_tip_depth_mm"] = finite_or_null(min_depth);
  }
  {
    const RootEnergyLedger& l = sim.root().ledger();
    j["energy_ledger_J"] = {{"precompression", l.precompression_J},
                            {"stiffening", l.stiffening_J},
                            {"new_element", l.new_element_J},
                            {"thickening", l.thickening_J},
                            {"added_mass_potential", l.added_mass_potential_J},
                            {"driver_work", l.driver_work_J},
                            {"accretion_kinetic", l.accretion_kinetic_J},
                            {"completion", l.completion_J},
                            {"anchoring_kinetic", l.anchoring_kinetic_J},
                            {"net", l.net_J()},
                            {"gross_supplied", l.gross_supplied_J}};
    j["guard_worst_energy_excess_fraction"] = sim.guard().worst_excess_fraction();
  }
  j["bending_stiffness_N_m2"] = scene.root.bending_stiffness_N_m2;
  {
    nlohmann::json cal = nlohmann::json::array();
    for (const auto& c : scene.calibration) {
      nlohmann::json e = {{"constant", c.constant}, {"quantity", c.quantity}, {"target", {c.target[0], c.target[1]}}};
      if (c.at_t_sim_s) e["at_t_sim_s"] = *c.at_t_sim_s;
      cal.push_back(e);
    }
    j["calibration"] = cal;
  }
  j["steps"] = sim.total_steps();
  j["growth_steps"] = sim.growth_steps();
  j["particles"] = sim.world().particles().size();
  j["soil_particles"] = sim.world().soil_count();
  j["dt_s"] = scene.numerics.dt_s;
  j["growth_dt_s"] = scene.numerics.growth_step_s();
  j["growth_soil_step_multiple"] = scene.numerics.growth_soil_step_multiple;
  j["critical_dt_s"] = stability.critical_dt_s;
  j["bed_critical_dt_s"] = stability.bed_critical_dt_s;
  j["threads"] = omp_get_max_threads();
  j["wall_time_s"] = std::chrono::duration<double>(wall).count();
  j["particle_steps_per_s"] = sim.particle_steps_per_s();
  j["surface_y_mm"] = snap.surface_y_mm;
  j["consolidation"] = {{"from_cache", sim.bed().from_cache},
                        {"wall_time_s", sim.consolidation_wall_time_s()},
                        {"steps", sim.bed().steps}};
  if (const auto& b = sim.bed().imported) {
    // A bed another engine settled ([bed] from_lammps_data); what a data file cannot carry (the
    // contacts' shear history) was lost, so the bed re-settled here first.
    j["bed_import"] = {{"file", b->file.string()},
                       {"atoms", b->atoms},
                       {"soil", b->soil},
                       {"root_atoms_skipped", b->root_atoms_skipped},
                       {"removed_under_root", b->removed_under_root},
                       {"velocities_and_spins", b->velocities},
                       {"resettle_s", b->resettle_s},
                       {"resettle_steps", b->resettle_steps},
                       {"surface_before_mm", b->surface_before_m * 1e3},
                       {"surface_after_mm", b->surface_after_m * 1e3},
                       {"surface_moved_mm", (b->surface_after_m - b->surface_before_m) * 1e3},
                       {"mean_displacement_mm", b->mean_displacement_m * 1e3},
                       {"max_displacement_mm", b->max_displacement_m * 1e3},
                       {"lost", "contact and wall shear-spring history (not in a data file)"}};
  }
  j["growth"] = {{"wall_time_s", sim.growth_wall_time_s()},
                 {"steps", sim.growth_steps()},
                 {"mean_awake_fraction", sim.mean_awake_fraction()},
                 {"sleeping", scene.sleep.enabled}};
  j["frames"] = frames.frames();
  j["render_ms_per_frame"] = frames.mean_render_ms();
  j["png_ms_per_frame"] = frames.mean_encode_ms();
  // The paper's measure: box-counting dimension of the final root's shape (Fig. 9(c)).
  if (sim.phase() == Phase::Done && scene.root.enabled) {
    const auto m = frames.measure_root(snap, scene.output.analysis_scale_px_per_mm);
    j["fractal_dimension"] = m.measured ? nlohmann::json(m.fractal_dimension) : nlohmann::json(nullptr);
    j["fractal_dimension_ci95"] = m.measured ? nlohmann::json::array({m.ci95_low, m.ci95_high}) : nlohmann::json(nullptr);
    j["fractal_dimension_r_squared"] = m.r_squared;
    j["fractal_dimension_status"] = m.status;
    j["skeleton_length_mm"] = m.skeleton_length_mm;
    j["analysis_scale_px_per_mm"] = m.scale_px_per_mm;
    if (snap.interface_y_mm) {
      // The paper's per-layer D (Fig. 11): the mask cut at the interface, each part counted alone.
      RendererPool pool;
      const RootDimensions dims = measure_root(snap, scene.output.analysis_scale_px_per_mm, pool);
      auto part = [](const std::optional<analysis::Analysis>& a) {
        return a && a->measurement.box.has_estimate ? nlohmann::json(a->measurement.box.fractal_dimension)
                                                     : nlohmann::json(nullptr);
      };
      j["fractal_dimension_top"] = part(dims.top);
      j["fractal_dimension_bottom"] = part(dims.bottom);
    }
  } else {
    j["fractal_dimension"] = nullptr;
  }
  write_file_atomic(run_dir / "summary.json", j.dump(2) + "\n");
}

}  // namespace rootdem::workflow
