#include "sim/species.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "common/error.hpp"

namespace rootdem {

namespace {

double reduced_mass(double ma, double mb) {
  if (ma == 0) return mb;
  if (mb == 0) return ma;
  return ma * mb / (ma + mb);
}

ContactParams resolve(const ContactParams& base, double stiffness_factor, DampingRule rule,
                      const ContactBody& a, const ContactBody& b) {
  ContactParams p = base;
  p.kn_N_m *= stiffness_factor;
  p.ks_N_m *= stiffness_factor;
  // Under the table rule a scaled spring keeps its damping ratio: C ∝ √(m·K) and m, K scale alike.
  ContactParams table = base;
  table.cn_Ns_m *= stiffness_factor;
  table.cs_Ns_m *= stiffness_factor;
  const Dashpots c = dashpot_constants(rule, table, p.kn_N_m, p.ks_N_m, a, b);
  p.cn_Ns_m = c.cn_Ns_m;
  p.cs_Ns_m = c.cs_Ns_m;
  return p;
}

}  // namespace

ModeMasses mode_masses(const ContactBody& a, const ContactBody& b) {
  auto inv_t = [](const ContactBody& c) { return c.mass_kg == 0 ? 0.0 : (c.rotates ? 3.0 : 1.0) / c.mass_kg; };
  const double inv = inv_t(a) + inv_t(b);
  const double lighter = a.mass_kg == 0 ? b.mass_kg : b.mass_kg == 0 ? a.mass_kg : std::min(a.mass_kg, b.mass_kg);
  return {reduced_mass(a.mass_kg, b.mass_kg), inv > 0 ? 1.0 / inv : 0.0, lighter};
}

Dashpots dashpot_constants(DampingRule rule, const ContactParams& table, double kn, double ks,
                           const ContactBody& a, const ContactBody& b) {
  const ModeMasses m = mode_masses(a, b);
  switch (rule) {
    case DampingRule::Table: return {table.cn_Ns_m, table.cs_Ns_m};
    case DampingRule::LighterMass:
      return {2.0 * std::sqrt(m.lighter_kg * kn), 2.0 * std::sqrt(m.lighter_kg * ks)};
    case DampingRule::PairCritical:
      return {2.0 * std::sqrt(m.normal_kg * kn), 2.0 * std::sqrt(m.tangential_kg * ks)};
  }
  return {table.cn_Ns_m, table.cs_Ns_m};
}

double layer_stiffness_factor(const SceneDef& scene, const Partner& a, const Partner& b) {
  if (scene.soil.stiffness_rule == LayerStiffnessRule::Table) return 1.0;
  // Reference elements of 1 mm radius, as Table 1's damping was computed for. In the reference pair
  // soil takes the reference density; a root or a wall keeps its own.
  const double r = 1e-3, t = scene.box.thickness_m;
  const double rho_ref = scene.soil.reference_density_kg_m3;
  auto m = [&](const Partner& p, bool reference) {
    if (p.density_kg_m3 == 0) return 0.0;  // a wall
    return disk_mass_kg(r, p.is_soil && reference ? rho_ref : p.density_kg_m3, t);
  };
  return reduced_mass(m(a, false), m(b, false)) / reduced_mass(m(a, true), m(b, true));
}

std::uint8_t SpeciesTable::soil_species(std::uint8_t layer, std::uint8_t size_class) const {
  return static_cast<std::uint8_t>(layer * soil_classes_ + size_class);
}

std::uint8_t SpeciesTable::root_species(std::uint8_t zone, bool fixed) const {
  return static_cast<std::uint8_t>(root_first_ + (fixed ? species_.size() - root_first_ - 1 : zone));
}

SpeciesTable build_species_table(const SceneDef& scene) {
  SpeciesTable table;
  const auto& soil = scene.soil;
  const double t = scene.box.thickness_m;
  const auto layers = static_cast<std::uint8_t>(soil.layers.size());
  table.soil_classes_ = static_cast<std::uint8_t>(soil.radii_m.size());
  table.root_material_ = layers;
  std::vector<double> density;
  for (std::uint8_t l = 0; l < layers; ++l) {
    for (std::uint8_t c = 0; c < table.soil_classes_; ++c) {
      std::ostringstream label;
      label << "soil[" << soil.layers[l].name << "] r=" << soil.radii_m[c] * 1e3 << " mm";
      const double rho = soil.layers[l].density_kg_m3;
      table.species_.push_back({l, c, false, soil.radii_m[c], disk_mass_kg(soil.radii_m[c], rho, t), label.str()});
      density.push_back(rho);
    }
  }
  table.root_first_ = static_cast<std::uint8_t>(table.species_.size());
  const auto& root = scene.root;
  const double rho_root = root.density_kg_m3;
  for (std::uint8_t z = 0; z < root.zone_diameters_m.size(); ++z) {
    const double r = root.zone_diameters_m[z] / 2;
    std::ostringstream label;
    label << "root r=" << r * 1e3 << " mm";
    table.species_.push_back({layers, z, false, r, disk_mass_kg(r, rho_root, t), label.str()});
    density.push_back(rho_root);
  }
  {
    const double r = root.zone_diameters_m.back() / 2;
    table.species_.push_back({layers, static_cast<std::uint8_t>(root.zone_diameters_m.size() - 1), true, r,
                              disk_mass_kg(r, rho_root, t), "root N0 (fixed)"});
    density.push_back(rho_root);
  }
  if (table.species_.size() > SpeciesTable::kMaxSpecies)
    throw InputError(scene.source.string() + ": too many layer × size combinations (" +
                     std::to_string(table.species_.size()) + "), allowed at most " +
                     std::to_string(SpeciesTable::kMaxSpecies));

  const auto n = table.species_.size();
  table.pair_.assign(SpeciesTable::kMaxSpecies * SpeciesTable::kMaxSpecies, ContactParams{});
  table.wall_.assign(SpeciesTable::kMaxSpecies, ContactParams{});
  const auto rule = scene.contacts.damping;
  for (std::size_t a = 0; a < n; ++a) {
    const auto& sa = table.species_[a];
    const bool a_root = sa.material == layers;
    const ContactBody body_a{sa.fixed ? 0.0 : sa.mass_kg, !a_root};
    for (std::size_t b = 0; b < n; ++b) {
      const auto& sb = table.species_[b];
      const bool b_root = sb.material == layers;
      const ContactBody body_b{sb.fixed ? 0.0 : sb.mass_kg, !b_root};
      const ContactParams& base = a_root && b_root ? scene.contacts.root_root
                                  : (a_root || b_root) ? scene.contacts.root_soil
                                                       : scene.contacts.soil_soil;
      const double factor = layer_stiffness_factor(scene, {density[a], !a_root}, {density[b], !b_root});
      table.pair_[a * SpeciesTable::kMaxSpecies + b] = resolve(base, factor, rule, body_a, body_b);
    }
    const double factor = layer_stiffness_factor(scene, {density[a], !a_root}, {0.0, false});
    table.wall_[a] = resolve(scene.contacts.wall_soil, factor, rule, body_a, ContactBody{0.0, false});
  }
  return table;
}

}  // namespace rootdem
