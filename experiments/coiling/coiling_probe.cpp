// coiling_probe SCENE [--set key=value]… --out FILE.json [--every-s S]
//
// Runs one scene (bed from the shared bed cache) and watches the root chain while it grows, to find
// why the paper-literal root coils: every S seconds of growth it records, per bond, the centre
// distance against eq. (10)'s rest length and the axial force; per interior element the turning
// angle between its two bonds; the growth spring's force; the soil's normal push on the root; the
// root's linear and angular momentum and the torque about N0 of the bond forces (a central force
// has none: any torque is the eq. (3) shear couple, which has no reaction on non-rotating elements);
// the energy budget. It writes one JSON with the time series and the first collapse / buckling
// events. The runtime guard's energy check is relaxed so the run is watched to its end; a guard stop
// (overlap, NaN) is recorded, not fatal.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include "common/json.hpp"
#include <string>
#include <vector>

#include "common/error.hpp"
#include "sim/bed_cache.hpp"
#include "sim/root_bond_law.hpp"
#include "sim/scene_toml.hpp"
#include "sim/simulation.hpp"

using namespace rootdem;
using nlohmann::json;

namespace {

struct Events {
  double collapse_t = -1, collapse_from_cap = -1;   // first ordinary bond shorter than ½ its rest length
  double crossing_t = -1;                           // first bond shorter than 5 % of its rest length
  double buckle_t = -1, buckle_from_cap = -1;       // first joint turned by more than 30°
  double coil_t = -1;                               // first time the last 10 mm have tortuosity > 1.5
};

class Probe : public SimulationObserver {
 public:
  Probe(const Simulation& sim, json& rows, Events& ev) : sim_(sim), rows_(rows), ev_(ev) {}

  void on_output(const Snapshot&, std::size_t) override {
    const World& w = sim_.world();
    const RootModel& root = sim_.root();
    const auto& s = w.particles().state;
    const auto& p = w.particles().props;
    const auto& chain = root.chain();
    const std::size_t n = chain.size();
    const double t = sim_.growth_time_s();
    const auto& bf = root.bond_forces();
    const bool extending = root.cap_extending();
    // Bonds.
    double min_ratio = 1e9, min_ratio_from_cap = -1, max_comp = 0, max_comp_from_cap = -1;
    double min_any = 1e9;
    std::vector<double> axial_profile;  // ordinary bonds from the cap back, first 30
    for (std::size_t k = n - 1; k >= 1; --k) {
      const std::uint32_t a = chain[k - 1], b = chain[k];
      const double d = std::hypot(s.x[b] - s.x[a], s.y[b] - s.y[a]);
      const double rest = bond_rest_length(p.radius_m[a], p.radius_m[b]);
      const bool growth = extending && k == n - 1;
      const double from_cap = double(n - 1 - k);
      min_any = std::min(min_any, d / rest);
      if (!growth) {
        if (d / rest < min_ratio) {
          min_ratio = d / rest;
          min_ratio_from_cap = from_cap;
        }
        if (k < bf.size() && bf[k].normal_N > max_comp) {
          max_comp = bf[k].normal_N;
          max_comp_from_cap = from_cap;
        }
        if (axial_profile.size() < 30 && k < bf.size()) axial_profile.push_back(bf[k].normal_N);
      }
    }
    // Joints: turning angle between consecutive bonds.
    double max_turn = 0, max_turn_from_cap = -1;
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const std::uint32_t a = chain[k - 1], b = chain[k], c = chain[k + 1];
      const double ax = s.x[b] - s.x[a], ay = s.y[b] - s.y[a], bx = s.x[c] - s.x[b], by = s.y[c] - s.y[b];
      const double turn = std::fabs(std::atan2(ax * by - ay * bx, ax * bx + ay * by)) * 180 / M_PI;
      if (turn > max_turn) {
        max_turn = turn;
        max_turn_from_cap = double(n - 1 - k);
      }
    }
    // Shape: tortuosity of the whole root and of its last 10 mm; lateral deviation from N0's vertical.
    double path = 0, path10 = 0, lateral = 0;
    std::size_t back10 = n - 1;
    for (std::size_t k = 1; k < n; ++k)
      path += std::hypot(s.x[chain[k]] - s.x[chain[k - 1]], s.y[chain[k]] - s.y[chain[k - 1]]);
    for (std::size_t k = n - 1; k >= 1 && path10 < 10e-3; --k) {
      path10 += std::hypot(s.x[chain[k]] - s.x[chain[k - 1]], s.y[chain[k]] - s.y[chain[k - 1]]);
      back10 = k - 1;
    }
    for (auto i : chain) lateral = std::max(lateral, std::fabs(s.x[i] - s.x[chain[0]]));
    const std::uint32_t cap = chain.back();
    const double chord = std::hypot(s.x[cap] - s.x[chain[0]], s.y[cap] - s.y[chain[0]]);
    const double chord10 = std::hypot(s.x[cap] - s.x[chain[back10]], s.y[cap] - s.y[chain[back10]]);
    const double tort = chord > 0 ? path / chord : 0, tort10 = chord10 > 0 ? path10 / chord10 : 0;
    // Lateral confinement: mean soil normal push per root element, and contacts touching.
    double soil_push = 0;
    std::size_t touching = 0;
    const auto& sc = root.soil_contacts();
    for (std::size_t c = 0; c < sc.root.size(); ++c) {
      const std::uint32_t a = sc.root[c], b = sc.soil[c];
      const double ov = p.radius_m[a] + p.radius_m[b] - std::hypot(s.x[b] - s.x[a], s.y[b] - s.y[a]);
      if (ov <= 0) continue;
      ++touching;
      soil_push += w.species().between(p.species[a], p.species[b]).kn_N_m * ov;
    }
    // Momentum of the moving root elements, and the torque of the bond forces about N0.
    double px = 0, py = 0, lz = 0, bond_torque = 0;
    const double ox = s.x[chain[0]], oy = s.y[chain[0]];
    for (auto i : chain) {
      if (p.inv_mass[i] == 0) continue;
      px += p.mass_kg[i] * s.vx[i];
      py += p.mass_kg[i] * s.vy[i];
      lz += p.mass_kg[i] * ((s.x[i] - ox) * s.vy[i] - (s.y[i] - oy) * s.vx[i]);
    }
    for (std::size_t k = 1; k < n && k < bf.size(); ++k) {
      const std::uint32_t a = chain[k - 1], b = chain[k];
      const double dx = s.x[b] - s.x[a], dy = s.y[b] - s.y[a];
      const double d = std::hypot(dx, dy);
      if (d == 0) continue;
      // Shear force on b along the left normal, its opposite on a: a couple of moment shear·d.
      bond_torque += bf[k].shear_N * d;
    }
    const auto e = w.energy();
    if (ev_.collapse_t < 0 && min_ratio < 0.5) {
      ev_.collapse_t = t;
      ev_.collapse_from_cap = min_ratio_from_cap;
    }
    if (ev_.crossing_t < 0 && min_any < 0.05) ev_.crossing_t = t;
    if (ev_.buckle_t < 0 && max_turn > 30) {
      ev_.buckle_t = t;
      ev_.buckle_from_cap = max_turn_from_cap;
    }
    if (ev_.coil_t < 0 && path > 12e-3 && tort10 > 1.5) ev_.coil_t = t;
    rows_.push_back({{"t_s", t},
                     {"elements", n},
                     {"length_mm", path * 1e3},
                     {"tortuosity", tort},
                     {"tortuosity_last10mm", tort10},
                     {"lateral_deviation_mm", lateral * 1e3},
                     {"tip_y_mm", s.y[cap] * 1e3},
                     {"min_bond_ratio", min_ratio},
                     {"min_bond_ratio_from_cap", min_ratio_from_cap},
                     {"max_bond_compression_N", max_comp},
                     {"max_bond_compression_from_cap", max_comp_from_cap},
                     {"axial_force_from_cap_N", axial_profile},
                     {"max_turn_deg", max_turn},
                     {"max_turn_from_cap", max_turn_from_cap},
                     {"growth_spring_N", root.growth_spring_force_N()},
                     {"soil_push_per_element_N", n ? soil_push / double(n) : 0.0},
                     {"soil_contacts_touching", touching},
                     {"root_momentum_kg_m_s", {px, py}},
                     {"root_angular_momentum_kg_m2_s", lz},
                     {"bond_shear_torque_N_m", bond_torque},
                     {"energy_total_J", e.total()},
                     {"energy_kinetic_J", e.kinetic_J},
                     {"supplied_J", root.supplied_energy_J()},
                     {"stiffenings", root.stiffenings()}});
  }

 private:
  const Simulation& sim_;
  json& rows_;
  Events& ev_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string scene_path, out_path;
  std::vector<SceneOverride> overrides;
  double every_s = 5e-4;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--set" && k + 1 < argc) overrides.push_back(parse_override(argv[++k]));
    else if (a == "--out" && k + 1 < argc) out_path = argv[++k];
    else if (a == "--every-s" && k + 1 < argc) every_s = std::stod(argv[++k]);
    else if (scene_path.empty()) scene_path = a;
    else {
      std::cerr << "coiling_probe: unexpected argument " << a << "\n";
      return 2;
    }
  }
  if (scene_path.empty() || out_path.empty()) {
    std::cerr << "usage: coiling_probe SCENE [--set key=value]... --out FILE.json [--every-s S]\n";
    return 2;
  }
  try {
    SceneDef scene = load_scene(scene_path, overrides);
    // Watch the run to its end: the energy guard would stop the paper-literal root early.
    scene.numerics.guard_energy_tolerance = 100;
    scene.output.times_s.clear();
    for (double t = 0; t <= scene.growth.duration_s + 1e-12; t += every_s) scene.output.times_s.push_back(t);
    Simulation sim(scene);
    json rows = json::array();
    Events ev;
    Probe probe(sim, rows, ev);
    const char* cache = std::getenv("ROOTDEM_BED_CACHE");
    const std::string home = std::getenv("HOME") ? std::getenv("HOME") : ".";
    sim.prepare_bed(cache ? cache : home + "/.cache/rootdem/beds", probe);
    std::string stop;
    try {
      sim.grow(probe);
    } catch (const SimulationError& e) {
      stop = e.what();
    }
    json out;
    out["scene"] = scene_path;
    json ov = json::array();
    for (const auto& o : overrides) ov.push_back(o.key + "=" + o.value);
    out["overrides"] = ov;
    out["stopped"] = stop;
    out["t_reached_s"] = sim.growth_time_s();
    out["events"] = {{"collapse_t_s", ev.collapse_t},   {"collapse_from_cap", ev.collapse_from_cap},
                     {"crossing_t_s", ev.crossing_t},   {"buckle_t_s", ev.buckle_t},
                     {"buckle_from_cap", ev.buckle_from_cap}, {"coil_t_s", ev.coil_t}};
    out["rows"] = rows;
    std::ofstream(out_path) << out.dump(1) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "coiling_probe: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
