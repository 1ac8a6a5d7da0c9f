#pragma once
// The cold description of a simulation: everything a scene file can set, already in SI units.
// `default_scene()` holds the paper's values (Table 1, Materials and Methods 1.2–1.3); a scene file
// overrides them key by key (sim/scene_toml.hpp). Nothing numeric is hidden elsewhere in sim/.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/contact_params.hpp"
#include "sim/penetrometer_def.hpp"
#include "sim/scene_controls.hpp"

namespace rootdem {

// How the dashpot constants of a contact are obtained.
enum class DampingRule {
  Table,        // Table 1's C values verbatim, whatever the sizes of the pair
  LighterMass,  // C = 2√(m·K) with m the lighter element of the pair (reproduces Table 1 exactly
                // for the 1 mm reference elements it was computed from)
  PairCritical, // critical damping of each contact mode of the pair: C_n = 2√(m_n·K_n) with the
                // reduced mass m_n = m_i m_j/(m_i+m_j); C_s = 2√(m_s·K_s) with the reduced mass of
                // the contact points, 1/m_s = Σ (1/m + r²/I), which includes the disks' rotation
};

enum class Integrator {
  Leapfrog,        // central difference (Cundall & Strack 1979): velocities at half steps
  VerletPredicted, // velocity Verlet; dashpots see the predicted full-step velocity v_n + a_n·Δt
};

// Soil layers are stacked from the top; `fraction` is the share of the bed's elements in the layer.
struct SoilLayerDef {
  std::string name = "uniform";
  double density_kg_m3 = 2568.3;
  double fraction = 1.0;
};

// How the soil–soil, wall–soil and root–soil springs are set for a layer whose density differs from
// the paper's uniform bed.
enum class LayerStiffnessRule {
  Table,              // Table 1's spring constants for every layer
  KeepPairFrequency,  // scale K with the pair's effective mass so √(K/m_eff) — hence the critical
                      // step and the damping ratio — equal the uniform bed's
};

struct BoxDef {
  double width_m = 0.200;
  double height_m = 0.250;              // the soil box once consolidated (paper 3.)
  double generation_height_m = 0.530;   // the extended box for generation and consolidation
  double thickness_m = 0.010;           // disk thickness = box width of the experiment
  bool lid = false;                     // a wall at height_m after consolidation
  // No disk of a state of this scene is wider than this (the readers refuse one that is).
  double largest_side_m() const { return std::max({width_m, height_m, generation_height_m}); }
};

struct SoilDef {
  std::uint32_t count = 28258;
  std::vector<double> radii_m{1.0e-3, 0.5e-3, 0.3e-3};  // equal shares (Table 1, radii in cm)
  std::vector<SoilLayerDef> layers{SoilLayerDef{}};
  LayerStiffnessRule stiffness_rule = LayerStiffnessRule::Table;
  double reference_density_kg_m3 = 2568.3;  // density Table 1's springs were chosen for
};

struct ContactTableDef {
  // Table 1 (SI). Wall–root contacts, which Table 1 does not list, use the wall–soil springs.
  ContactParams soil_soil{1000, 250, 0.568104, 0.284052, 0.5};
  ContactParams wall_soil{3000, 750, 0.983985, 0.491992, 0.5};
  ContactParams root_soil{1000, 250, 0.367407, 0.183704, 0.025};
  ContactParams root_root{300, 180, 0.201237, 0.155878, 0.0};  // no slider (paper 1.2.3)
  DampingRule damping = DampingRule::PairCritical;
};

struct NumericsDef {
  double dt_s = 2.5e-5;                // the step of the bed's consolidation (and of growth unless set)
  // The step of the growth phase; 0: dt_s. The root chain's own modes may need a smaller step than
  // the bed, which the consolidation never exercises (the root is held fixed there).
  double growth_dt_s = 0;
  double growth_step_s() const { return growth_dt_s > 0 ? growth_dt_s : dt_s; }
  // Multi-rate growth: the soil advances once every this many growth steps, by that many steps at
  // once, under the root's push averaged over them (equal and opposite impulses, so momentum is
  // exact); the root advances every step. 1: every element every step. The soil's step,
  // growth_soil_step_multiple · growth_step_s(), may not exceed dt_s, the step the bed settled at.
  std::uint32_t growth_soil_step_multiple = 1;
  Integrator integrator = Integrator::Leapfrog;
  double gravity_m_s2 = 9.81;
  double skin_m = 0.2e-3;              // smallest Verlet-list skin (LAMMPS uses 0.2 mm on this bed)
  double max_skin_m = 0.6e-3;          // largest skin, for fast-moving beds (the falling phase)
  std::uint32_t rebuild_target_steps = 10;  // the skin is sized so the soil's fastest-travelling element needs this many steps to use it
  std::uint32_t sort_every_rebuilds = 50;  // spatial re-sort of the soil for cache locality
  std::uint32_t threads = 0;           // 0 = OpenMP default
  // Below this many integrated elements a step runs on one thread: starting a parallel region
  // costs more than the work it shares (and spinning threads starve each other on a busy machine).
  std::uint32_t parallel_min_elements = 2048;
  double guard_overlap_fraction = 1.5; // stop when an overlap exceeds this many smaller radii
  std::uint32_t guard_every_steps = 200;
  double guard_energy_tolerance = 0.05;  // relative excess of mechanical energy over energy supplied
  bool allow_unstable = false;         // run even when dt exceeds the predicted critical step
};

struct ConsolidationDef {
  double duration_s = 1.0;
};

struct RootDef {
  bool enabled = true;
  double n0_x_m = 0.100;               // N0 centre (fixed in space), on the box's centre line
  double n0_y_m = 0.232;               // below the settled surface (≈ 240 mm) so the soil covers it
  std::uint32_t initial_elements = 10; // N0 … Nc (paper Fig. 4)
  std::vector<double> zone_diameters_m{1.0e-3, 1.5e-3, 2.0e-3};  // cap zone, next zone, mature
  std::vector<std::uint32_t> zone_elements{4, 5};  // elements in the cap zone and the next zone
  double density_kg_m3 = 1074.2;
  double precompressed_length_m = 0.05e-3;   // d_c: spring length when a new cap is made
  double extended_length_m = 0.3333e-3;      // d_e: length at which the new element is complete
  double spring_natural_length_m = 0.6667e-3;// natural length of the pre-compressed spring (> d_e)
  double virtual_spring_kn_N_m = 300;        // initial stiffness of the pre-compressed spring
  double stall_time_s = 0.025;               // a cap that has not extended for this long is stiffened
  double stiffening_factor = 1.5;
  double max_virtual_spring_kn_N_m = 3000;
  double zone_transition_s = 0.002;          // time over which an element thickens to its new zone
  // Bending stiffness EI of the root (N·m²), a three-body angular spring EI / L_rest at each
  // interior element; 0: none (the paper's chain of central springs).
  double bending_stiffness_N_m2 = 0;
  // Options the paper does not have (off by default; see experiments/coiling/README.md):
  double supply_limit_m_s = 0;               // at most one mature spacing of root per (spacing / limit) s; 0: none
  double direction_span_m = 0.0;             // root axis length that sets the new cap's direction; 0: the last bond
  bool anchor_mature = false;                // mature (zone 2) elements are held in space like N0
  bool reaction_on_origin = false;           // the growth spring's push on the old cap is dropped (a driver)
};

struct GrowthDef {
  double duration_s = 0.20;                  // Table 2's simulated span
};

struct SleepDef {
  bool enabled = false;                // off unless an equivalence test shows it changes nothing reported
  double velocity_m_s = 2e-3;          // below this speed (and acceleration) an element may sleep
  double quiet_time_s = 0.005;         // …for this long before it sleeps
  double wake_radius_m = 10e-3;        // elements within this distance of the root tip stay awake
};

// Table 2's experimental times (h): the photographs the simulated frames stand beside.
inline const std::vector<double> kTable2ExperimentHours{0.0,  11.5,  22.5,  36.5,  48.5,  60.5,  72.5,  84.5,
                                                        98.5, 109.5, 121.5, 132.5, 143.0, 157.0, 168.5, 181.0};

struct OutputDef {
  // Table 2's times on the simulated clock, t_exp / 905 h/s exactly (the table prints them rounded
  // to 0.01 s); default_scene() fills them in.
  std::vector<double> times_s;
  double timeseries_every_s = 0.0025;
  double checkpoint_every_s = 0.05;
  double scale_px_per_mm = 4.0;
  double analysis_scale_px_per_mm = 10.0;  // the final root's mask for its fractal dimension
  bool render = true;
  bool movie = false;
};

struct TimeScaleDef {
  double exp_h_per_sim_s = 905.0;      // Table 2: t_sim = 0.20 s ↔ 181 h
};

// A bed settled elsewhere, used instead of generating and consolidating one (sim/bed_import.hpp).
struct BedImportDef {
  std::filesystem::path from_lammps_data;  // empty: generate and consolidate (paper 1.3)
  double resettle_s = 0.05;                // settling in rootdem's box after the import
};

// What a scene runs once its bed is consolidated: the root's growth (the paper), or a penetrometer
// probe driven through the same bed (sim/penetrometer_def.hpp).
enum class SceneKind { root, penetrometer };

struct SceneDef {
  std::string name = "scene";
  std::uint64_t seed = 1;
  SceneKind kind = SceneKind::root;
  BoxDef box;
  SoilDef soil;
  ContactTableDef contacts;
  NumericsDef numerics;
  ConsolidationDef consolidation;
  RootDef root;
  GrowthDef growth;
  SleepDef sleep;
  OutputDef output;
  TimeScaleDef time_scale;
  BedImportDef bed;
  PenetrometerDef penetrometer;          // kind = penetrometer
  ControlsDef controls;                  // the report's control variants; defaults in every paper scene
  std::vector<CalibrationDef> calibration;  // which quantity each free constant was tuned on
  std::filesystem::path source;        // file the scene came from (for messages)
};

SceneDef default_scene();

}  // namespace rootdem
