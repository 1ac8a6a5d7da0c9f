#include "sim/scene_toml.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "common/error.hpp"
#include "sim/units.hpp"

namespace rootdem {

namespace {

using units::m_per_mm;

// Reads one TOML table, remembering which keys were consumed so the rest can be reported.
class Section {
 public:
  Section(const toml::table* table, std::string name, std::string source)
      : table_(table), name_(std::move(name)), source_(std::move(source)) {}

  bool present() const { return table_ != nullptr; }
  bool has(const std::string& key) const { return table_ && table_->contains(key); }

  double number(const std::string& key, double fallback, double lo, double hi, bool lo_open = false,
                const char* unit = "") {
    const toml::node* node = take(key);
    if (!node) return fallback;
    std::optional<double> v = node->value<double>();
    if (!v || node->is_boolean() || node->is_string()) fail(key, *node, "must be a number");
    check_range(key, *node, *v, lo, hi, lo_open, unit);
    return *v;
  }

  std::uint64_t integer(const std::string& key, std::uint64_t fallback, std::uint64_t lo, std::uint64_t hi) {
    const toml::node* node = take(key);
    if (!node) return fallback;
    const auto v = node->value_exact<std::int64_t>();
    if (!v) fail(key, *node, "must be an integer");
    if (*v < static_cast<std::int64_t>(lo) || *v > static_cast<std::int64_t>(hi))
      fail(key, *node, "= " + std::to_string(*v) + " out of range, allowed [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "]");
    return static_cast<std::uint64_t>(*v);
  }

  bool boolean(const std::string& key, bool fallback) {
    const toml::node* node = take(key);
    if (!node) return fallback;
    const auto v = node->value_exact<bool>();
    if (!v) fail(key, *node, "must be true or false");
    return *v;
  }

  std::string text(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed = {}) {
    const toml::node* node = take(key);
    if (!node) return fallback;
    const auto v = node->value_exact<std::string>();
    if (!v) fail(key, *node, "must be a string");
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *v) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
      fail(key, *node, "= \"" + *v + "\" not allowed, allowed " + list);
    }
    return *v;
  }

  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback, double lo,
                              double hi, std::size_t min_n, std::size_t max_n, const char* unit = "") {
    const toml::node* node = take(key);
    if (!node) return fallback;
    const toml::array* arr = node->as_array();
    if (!arr) fail(key, *node, "must be an array of numbers");
    if (arr->size() < min_n || arr->size() > max_n)
      fail(key, *node, "has " + std::to_string(arr->size()) + " entries, allowed " + std::to_string(min_n) +
                           "–" + std::to_string(max_n));
    std::vector<double> out;
    for (std::size_t k = 0; k < arr->size(); ++k) {
      const toml::node& e = *arr->get(k);
      const auto v = e.value<double>();
      if (!v || e.is_boolean() || e.is_string()) fail(key + "[" + std::to_string(k) + "]", e, "must be a number");
      check_range(key + "[" + std::to_string(k) + "]", e, *v, lo, hi, true, unit);
      out.push_back(*v);
    }
    return out;
  }

  const toml::table* subtable(const std::string& key) {
    const toml::node* node = take(key);
    if (!node) return nullptr;
    if (!node->is_table()) fail(key, *node, "must be a table");
    return node->as_table();
  }

  // Reads the table `key` (absent: every key at its default) with `read(Section&)`, then refuses any
  // key of it that nothing read. Nested tables are named "outer.key" in messages.
  template <class Read>
  void section(const std::string& key, Read&& read) {
    Section s(subtable(key), nested_ ? name_ + "." + key : key, source_);
    s.nested_ = true;
    read(s);
    s.finish();
  }

  const toml::array* table_array(const std::string& key) {
    const toml::node* node = take(key);
    if (!node) return nullptr;
    if (!node->is_array_of_tables()) fail(key, *node, "must be an array of tables ([[" + name_ + "." + key + "]])");
    return node->as_array();
  }

  // Reports the first key of this table that nothing read.
  void finish() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_) {
      const std::string key(k.str());
      if (!used_.count(key))
        throw InputError(where(v) + ": unknown key '" + key + "' in [" + name_ + "] (typo? see the shipped scenes)");
    }
  }

  [[noreturn]] void fail(const std::string& key, const toml::node& node, const std::string& what) const {
    throw InputError(where(node) + ": [" + name_ + "] " + key + " " + what);
  }

 private:
  const toml::node* take(const std::string& key) {
    if (!table_) return nullptr;
    used_.insert(key);
    return table_->get(key);
  }

  void check_range(const std::string& key, const toml::node& node, double v, double lo, double hi,
                   bool lo_open, const char* unit) const {
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
    if (ok) return;
    std::ostringstream msg;
    msg << "= " << v << " out of range, allowed " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
    if (*unit) msg << " " << unit;
    fail(key, node, msg.str());
  }

  std::string where(const toml::node& node) const {
    const auto line = node.source().begin.line;
    return line ? source_ + ":" + std::to_string(line) : source_;
  }

  const toml::table* table_;
  std::string name_;
  std::string source_;
  std::set<std::string> used_;
  bool nested_ = false;  // a table inside a section, not the top level
};

ContactParams read_contact(Section& s, const ContactParams& d, bool with_friction) {
  ContactParams c = d;
  c.kn_N_m = s.number("kn_N_m", d.kn_N_m, 0, 1e9, true, "N/m");
  c.ks_N_m = s.number("ks_N_m", d.ks_N_m, 0, 1e9, false, "N/m");
  c.cn_Ns_m = s.number("cn_Ns_m", d.cn_Ns_m, 0, 1e6, false, "N·s/m");
  c.cs_Ns_m = s.number("cs_Ns_m", d.cs_Ns_m, 0, 1e6, false, "N·s/m");
  if (with_friction) c.mu = s.number("mu", d.mu, 0, 10);
  return c;
}

DampingRule damping_rule(const std::string& s) {
  if (s == "table") return DampingRule::Table;
  if (s == "lighter_mass") return DampingRule::LighterMass;
  return DampingRule::PairCritical;
}

// [penetrometer]: the probe of a penetrometer scene (sim/penetrometer_def.hpp).
void read_penetrometer(Section& s, SceneDef& sc) {
  auto& p = sc.penetrometer;
  const double width_mm = sc.box.width_m / m_per_mm;
  p.diameter_m = s.number("diameter_mm", p.diameter_m / m_per_mm, 0, width_mm / 2, true, "mm") * m_per_mm;
  p.tip = s.text("tip", "cone", {"cone", "flat"}) == "flat" ? ProbeTip::flat : ProbeTip::cone;
  p.cone_semi_angle_deg = s.number("cone_semi_angle_deg", p.cone_semi_angle_deg, 0, 89.9, true, "deg");
  p.speed_m_s = s.number("speed_mm_s", p.speed_m_s / m_per_mm, 0, 1e5, true, "mm/s") * m_per_mm;
  p.mu = s.number("mu", p.mu, 0, 10);
  if (s.present() && s.has("axis_x_mm"))
    p.axis_x_m = s.number("axis_x_mm", 0, 0, width_mm, true, "mm") * m_per_mm;
  p.start_above_surface_m = s.number("start_above_surface_mm", p.start_above_surface_m / m_per_mm, 0, 1000, false, "mm") * m_per_mm;
  p.max_depth_m = s.number("max_depth_mm", p.max_depth_m / m_per_mm, 0, 1e5, true, "mm") * m_per_mm;
  p.floor_clearance_m = s.number("floor_clearance_mm", p.floor_clearance_m / m_per_mm, 0, 1e5, false, "mm") * m_per_mm;
  p.sample_every_m = s.number("sample_every_mm", p.sample_every_m / m_per_mm, 0, 1000, true, "mm") * m_per_mm;
}

// One [[calibration]] entry: the constant must be a key this scene sets, the quantity one the
// report reads, a time only for a time-series quantity and within the growth.
CalibrationDef read_calibration(Section s, const toml::table& root, const SceneDef& sc) {
  CalibrationDef c;
  const auto in = [](const std::string& q, const auto& list) {
    return std::find_if(std::begin(list), std::end(list), [&](const char* k) { return q == k; }) != std::end(list);
  };
  c.constant = s.text("constant", "");
  if (c.constant.empty() || !root.at_path(c.constant))
    throw InputError(sc.source.string() + ": [[calibration]] constant = \"" + c.constant +
                     "\" is not a key this scene sets (allowed a dotted key such as \"root.virtual_spring_kn_N_m\")");
  c.quantity = s.text("quantity", "");
  if (s.has("at_t_sim_s")) {
    // Not bounded by growth.duration_s: a shortened run (an override) keeps its scene valid, and the
    // report calls the entry inconclusive when its runs end before at_t_sim_s.
    c.at_t_sim_s = s.number("at_t_sim_s", 0, 0, 1e4, false, "s");
    if (!in(c.quantity, kTimeseriesQuantities))
      throw InputError(sc.source.string() + ": [[calibration]] quantity = \"" + c.quantity +
                       "\" with at_t_sim_s: allowed a timeseries.csv column (root_length_mm, tip_x_mm, tip_depth_mm, cap_reaction_N)");
  } else if (!in(c.quantity, kSummaryQuantities)) {
    throw InputError(sc.source.string() + ": [[calibration]] quantity = \"" + c.quantity +
                     "\" is not a summary.json number the report reads (e.g. tip_depth_mm, fractal_dimension, tortuosity)");
  }
  const std::vector<double> t = s.numbers("target", {}, -1e300, 1e300, 2, 2);
  if (t.size() != 2 || t[0] > t[1])
    throw InputError(sc.source.string() + ": [[calibration]] target must be [low, high] with low <= high");
  c.target = {t[0], t[1]};
  s.finish();
  return c;
}

SceneDef read_scene(const toml::table& root, const std::string& source) {
  SceneDef sc = default_scene();
  sc.source = source;
  Section top(&root, "top level", source);

  top.section("scene", [&](Section& s) {
    sc.name = s.text("name", sc.name);
    sc.seed = s.integer("seed", sc.seed, 0, (1ull << 62));
    sc.kind = s.text("kind", "root", {"root", "penetrometer"}) == "penetrometer" ? SceneKind::penetrometer : SceneKind::root;
  });
  top.section("box", [&](Section& s) {
    auto& b = sc.box;
    b.width_m = s.number("width_mm", b.width_m / m_per_mm, 1, 1e5, false, "mm") * m_per_mm;
    b.height_m = s.number("height_mm", b.height_m / m_per_mm, 1, 1e5, false, "mm") * m_per_mm;
    b.generation_height_m =
        s.number("generation_height_mm", b.generation_height_m / m_per_mm, b.height_m / m_per_mm, 1e6, false, "mm") *
        m_per_mm;
    b.thickness_m = s.number("thickness_mm", b.thickness_m / m_per_mm, 0.01, 1e4, false, "mm") * m_per_mm;
    b.lid = s.boolean("lid", b.lid);
  });
  top.section("soil", [&](Section& s) {
    auto& so = sc.soil;
    so.count = static_cast<std::uint32_t>(s.integer("count", so.count, 0, 5'000'000));
    auto radii = s.numbers("radii_mm", {1.0, 0.5, 0.3}, 0.001, 100, 1, 4, "mm");
    so.radii_m.clear();
    for (double r : radii) so.radii_m.push_back(r * m_per_mm);
    so.reference_density_kg_m3 =
        s.number("reference_density_g_cm3", so.reference_density_kg_m3 / 1e3, 0.01, 100, true, "g/cm³") * 1e3;
    const std::string rule = s.text("stiffness_rule", "table", {"table", "keep_pair_frequency"});
    so.stiffness_rule = rule == "table" ? LayerStiffnessRule::Table : LayerStiffnessRule::KeepPairFrequency;
    if (const toml::array* layers = s.table_array("layers")) {
      so.layers.clear();
      if (layers->size() > 4) s.fail("layers", *layers, "has " + std::to_string(layers->size()) + " layers, allowed 1–4");
      double total = 0;
      for (std::size_t k = 0; k < layers->size(); ++k) {
        Section l(layers->get(k)->as_table(), "soil.layers[" + std::to_string(k) + "]", source);
        SoilLayerDef def;
        def.name = l.text("name", "layer" + std::to_string(k));
        def.density_kg_m3 = l.number("density_g_cm3", 2.5683, 0.01, 100, true, "g/cm³") * 1e3;
        def.fraction = l.number("fraction", 1.0, 0, 1, true);
        total += def.fraction;
        l.finish();
        so.layers.push_back(def);
      }
      if (std::fabs(total - 1.0) > 1e-6)
        s.fail("layers", *layers, "fractions sum to " + std::to_string(total) + ", allowed 1");
    }
  });
  top.section("contacts", [&](Section& s) {
    auto& c = sc.contacts;
    const std::string rule = s.text("damping", "pair_critical", {"table", "lighter_mass", "pair_critical"});
    c.damping = damping_rule(rule);
    s.section("soil_soil", [&](Section& t) { c.soil_soil = read_contact(t, c.soil_soil, true); });
    s.section("wall_soil", [&](Section& t) { c.wall_soil = read_contact(t, c.wall_soil, true); });
    s.section("root_soil", [&](Section& t) { c.root_soil = read_contact(t, c.root_soil, true); });
    s.section("root_root", [&](Section& t) { c.root_root = read_contact(t, c.root_root, false); });
  });
  top.section("numerics", [&](Section& s) {
    auto& n = sc.numerics;
    n.dt_s = s.number("dt_s", n.dt_s, 0, 1.0, true, "s");
    n.growth_dt_s = s.number("growth_dt_s", n.growth_dt_s, 0, n.dt_s, false, "s (0: dt_s)");
    const std::string integ = s.text("integrator", "leapfrog", {"leapfrog", "verlet_predicted"});
    n.integrator = integ == "leapfrog" ? Integrator::Leapfrog : Integrator::VerletPredicted;
    // The soil's growth step is a whole number of growth steps, no larger than the bed's own step.
    const double most = std::floor(n.dt_s / n.growth_step_s() * (1 + 1e-9));
    n.growth_soil_step_multiple = static_cast<std::uint32_t>(
        s.integer("growth_soil_step_multiple", n.growth_soil_step_multiple, 1, static_cast<std::uint64_t>(std::max(1.0, most))));
    n.gravity_m_s2 = s.number("gravity_m_s2", n.gravity_m_s2, 0, 1000, false, "m/s²");
    n.skin_m = s.number("skin_mm", n.skin_m / m_per_mm, 0.001, 100, false, "mm") * m_per_mm;
    n.max_skin_m = s.number("max_skin_mm", n.max_skin_m / m_per_mm, n.skin_m / m_per_mm, 100, false, "mm") * m_per_mm;
    n.rebuild_target_steps = static_cast<std::uint32_t>(s.integer("rebuild_target_steps", n.rebuild_target_steps, 1, 1'000'000));
    n.sort_every_rebuilds = static_cast<std::uint32_t>(s.integer("sort_every_rebuilds", n.sort_every_rebuilds, 0, 1'000'000));
    n.threads = static_cast<std::uint32_t>(s.integer("threads", n.threads, 0, 256));
    n.parallel_min_elements =
        static_cast<std::uint32_t>(s.integer("parallel_min_elements", n.parallel_min_elements, 0, 100'000'000));
    n.guard_overlap_fraction = s.number("guard_overlap_fraction", n.guard_overlap_fraction, 0, 2, true);
    n.guard_every_steps = static_cast<std::uint32_t>(s.integer("guard_every_steps", n.guard_every_steps, 1, 1'000'000));
    n.guard_energy_tolerance = s.number("guard_energy_tolerance", n.guard_energy_tolerance, 0, 100, true);
    n.allow_unstable = s.boolean("allow_unstable", n.allow_unstable);
  });
  top.section("consolidation", [&](Section& s) {
    sc.consolidation.duration_s = s.number("duration_s", sc.consolidation.duration_s, 0, 1000, false, "s");
  });
  top.section("root", [&](Section& s) {
    auto& r = sc.root;
    r.enabled = s.boolean("enabled", r.enabled);
    r.n0_x_m = s.number("n0_x_mm", r.n0_x_m / m_per_mm, 0, sc.box.width_m / m_per_mm, true, "mm") * m_per_mm;
    r.n0_y_m = s.number("n0_y_mm", r.n0_y_m / m_per_mm, 0, sc.box.height_m / m_per_mm, true, "mm") * m_per_mm;
    r.initial_elements = static_cast<std::uint32_t>(s.integer("initial_elements", r.initial_elements, 2, 10'000));
    auto diam = s.numbers("zone_diameters_mm", {1.0, 1.5, 2.0}, 0.01, 100, 3, 3, "mm");
    r.zone_diameters_m = {diam[0] * m_per_mm, diam[1] * m_per_mm, diam[2] * m_per_mm};
    auto zones = s.numbers("zone_elements", {4, 5}, 0, 10'000, 2, 2);
    r.zone_elements = {static_cast<std::uint32_t>(zones[0]), static_cast<std::uint32_t>(zones[1])};
    r.density_kg_m3 = s.number("density_g_cm3", r.density_kg_m3 / 1e3, 0.01, 100, true, "g/cm³") * 1e3;
    r.extended_length_m = s.number("extended_length_mm", r.extended_length_m / m_per_mm, 0, 100, true, "mm") * m_per_mm;
    r.precompressed_length_m =
        s.number("precompressed_length_mm", r.precompressed_length_m / m_per_mm, 0, r.extended_length_m / m_per_mm, true, "mm") *
        m_per_mm;
    r.spring_natural_length_m =
        s.number("spring_natural_length_mm", r.spring_natural_length_m / m_per_mm, r.extended_length_m / m_per_mm, 100, true, "mm") *
        m_per_mm;
    r.virtual_spring_kn_N_m = s.number("virtual_spring_kn_N_m", r.virtual_spring_kn_N_m, 0, 1e7, true, "N/m");
    r.stall_time_s = s.number("stall_time_s", r.stall_time_s, 0, 100, true, "s");
    r.stiffening_factor = s.number("stiffening_factor", r.stiffening_factor, 1, 100, false);
    r.max_virtual_spring_kn_N_m =
        s.number("max_virtual_spring_kn_N_m", r.max_virtual_spring_kn_N_m, r.virtual_spring_kn_N_m, 1e7, false, "N/m");
    r.zone_transition_s = s.number("zone_transition_s", r.zone_transition_s, 0, 100, false, "s");
    r.bending_stiffness_N_m2 = s.number("bending_stiffness_N_m2", r.bending_stiffness_N_m2, 0, 1.0, false, "N·m²");
    r.supply_limit_m_s = s.number("supply_limit_mm_s", r.supply_limit_m_s / m_per_mm, 0, 1e6, false, "mm/s (0: none)") * m_per_mm;
    r.anchor_mature = s.boolean("anchor_mature", r.anchor_mature);
    const std::string reaction = s.text("growth_reaction", r.reaction_on_origin ? "origin" : "neighbour", {"origin", "neighbour"});
    r.reaction_on_origin = reaction == "origin";
    r.direction_span_m = s.number("direction_span_mm", r.direction_span_m / m_per_mm, 0, 1000, false, "mm") * m_per_mm;
  });
  top.section("penetrometer", [&](Section& s) { read_penetrometer(s, sc); });
  top.section("controls", [&](Section& s) {
    sc.controls.root_soil_contacts = s.boolean("root_soil_contacts", sc.controls.root_soil_contacts);
    sc.controls.gravity_after_consolidation = s.boolean("gravity_after_consolidation", sc.controls.gravity_after_consolidation);
  });
  top.section("growth", [&](Section& s) {
    sc.growth.duration_s = s.number("duration_s", sc.growth.duration_s, 0, 1000, false, "s");
  });
  top.section("sleeping", [&](Section& s) {
    auto& z = sc.sleep;
    z.enabled = s.boolean("enabled", z.enabled);
    z.velocity_m_s = s.number("velocity_mm_s", z.velocity_m_s / m_per_mm, 0, 1e6, true, "mm/s") * m_per_mm;
    z.quiet_time_s = s.number("quiet_time_s", z.quiet_time_s, 0, 100, false, "s");
    z.wake_radius_m = s.number("wake_radius_mm", z.wake_radius_m / m_per_mm, 0, 1e5, false, "mm") * m_per_mm;
  });
  top.section("output", [&](Section& s) {
    auto& o = sc.output;
    o.times_s = s.numbers("times_s", o.times_s, -1e-12, sc.growth.duration_s + 1e-12, 0, 10'000, "s");
    for (std::size_t k = 1; k < o.times_s.size(); ++k)
      if (o.times_s[k] <= o.times_s[k - 1])
        throw InputError(source + ": [output] times_s must increase strictly (entry " + std::to_string(k) + ")");
    o.timeseries_every_s = s.number("timeseries_every_s", o.timeseries_every_s, 0, 1000, true, "s");
    o.checkpoint_every_s = s.number("checkpoint_every_s", o.checkpoint_every_s, 0, 1e6, true, "s");
    o.scale_px_per_mm = s.number("scale_px_per_mm", o.scale_px_per_mm, 0.5, 50, false, "px/mm");
    o.analysis_scale_px_per_mm = s.number("analysis_scale_px_per_mm", o.analysis_scale_px_per_mm, 0.5, 50, false, "px/mm");
    o.render = s.boolean("render", o.render);
    o.movie = s.boolean("movie", o.movie);
  });
  top.section("time_scale", [&](Section& s) {
    sc.time_scale.exp_h_per_sim_s = s.number("exp_h_per_sim_s", sc.time_scale.exp_h_per_sim_s, 0, 1e12, true, "h/s");
  });
  // [bed]: start from a bed settled by another engine (sim/bed_import.hpp). A relative path is
  // taken from the scene file's folder.
  top.section("bed", [&](Section& s) {
    const std::string data = s.text("from_lammps_data", "");
    if (!data.empty()) {
      const std::filesystem::path p(data);
      sc.bed.from_lammps_data = p.is_absolute() ? p : std::filesystem::path(source).parent_path() / p;
    }
    sc.bed.resettle_s = s.number("resettle_s", sc.bed.resettle_s, 0, 100, false, "s");
  });
  if (const toml::array* entries = top.table_array("calibration"))
    for (std::size_t k = 0; k < entries->size(); ++k)
      sc.calibration.push_back(
          read_calibration(Section(entries->get(k)->as_table(), "calibration[" + std::to_string(k) + "]", source), root, sc));
  top.finish();

  // Cross-key checks.
  const auto& r = sc.root;
  if (r.enabled && r.n0_y_m - r.zone_diameters_m[2] < 0)
    throw InputError(source + ": [root] n0_y_mm puts the root below the floor");
  const auto& n = sc.numerics;
  if (n.growth_soil_step_multiple > 1 && n.integrator != Integrator::Leapfrog)
    throw InputError(source + ": [numerics] growth_soil_step_multiple > 1 needs integrator = \"leapfrog\"");
  if (n.growth_soil_step_multiple > 1 && sc.sleep.enabled)
    throw InputError(source + ": [numerics] growth_soil_step_multiple > 1 needs [sleeping] enabled = false");
  return sc;
}

toml::table parse_with_overrides(const std::string& text, const std::string& source,
                                 const std::vector<SceneOverride>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  for (const auto& o : overrides) {
    toml::table value_doc;
    try {
      value_doc = toml::parse("v = " + o.value);
    } catch (const toml::parse_error& e) {
      throw InputError("override " + o.key + "=" + o.value + ": not a TOML value (" + std::string(e.description()) + ")");
    }
    toml::table* t = &root;
    std::string rest = o.key;
    for (std::size_t dot; (dot = rest.find('.')) != std::string::npos;) {
      const std::string part = rest.substr(0, dot);
      rest = rest.substr(dot + 1);
      toml::node* next = t->get(part);
      if (!next) {
        t->insert(part, toml::table{});
        next = t->get(part);
      }
      if (!next->is_table()) throw InputError("override " + o.key + ": '" + part + "' is not a table");
      t = next->as_table();
    }
    t->insert_or_assign(rest, *value_doc.get("v"));
  }
  return root;
}

}  // namespace

SceneOverride parse_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("override '" + assignment + "': expected dotted.key=value");
  return {assignment.substr(0, eq), assignment.substr(eq + 1)};
}

SceneDef parse_scene_text(const std::string& text, const std::string& source,
                          const std::vector<SceneOverride>& overrides) {
  const toml::table root = parse_with_overrides(text, source, overrides);
  return read_scene(root, source);
}

std::string scene_text_with_overrides(const std::string& text, const std::string& source,
                                      const std::vector<SceneOverride>& overrides) {
  if (overrides.empty()) return text;
  std::ostringstream out;
  out << "# " << source << " with overrides:";
  for (const auto& o : overrides) out << " " << o.key << "=" << o.value;
  out << "\n" << parse_with_overrides(text, source, overrides) << "\n";
  return out.str();
}

SceneDef load_scene(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read scene file");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_scene_text(buf.str(), path.string(), overrides);
}

}  // namespace rootdem
