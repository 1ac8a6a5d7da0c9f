#pragma once
// A species is one kind of element as far as contacts are concerned: a material (soil layer or
// root) and a size class. All contact parameters are resolved per ordered species pair once, so the
// force kernel does one table look-up per contact and no mass arithmetic.
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "sim/contact_params.hpp"
#include "sim/scene.hpp"

namespace rootdem {

struct SpeciesInfo {
  std::uint8_t material = 0;    // 0..layers-1 soil layers; `layers` = root
  std::uint8_t size_class = 0;
  bool fixed = false;           // held in space (infinite mass for damping purposes)
  double radius_m = 0;
  double mass_kg = 0;
  std::string label;            // e.g. "soil[top] r=0.3 mm", for messages
};

class SpeciesTable {
 public:
  static constexpr std::size_t kMaxSpecies = 16;

  const ContactParams& between(std::uint8_t a, std::uint8_t b) const {
    return pair_[a * kMaxSpecies + b];
  }
  const ContactParams& with_wall(std::uint8_t a) const { return wall_[a]; }
  const std::vector<SpeciesInfo>& species() const { return species_; }
  std::uint8_t root_material() const { return root_material_; }

  // The species of a soil element of layer `layer`, size class `size_class`; of a root element.
  std::uint8_t soil_species(std::uint8_t layer, std::uint8_t size_class) const;
  std::uint8_t root_species(std::uint8_t zone, bool fixed) const;

  friend SpeciesTable build_species_table(const SceneDef& scene);

 private:
  std::vector<SpeciesInfo> species_;
  std::vector<ContactParams> pair_;
  std::vector<ContactParams> wall_;
  std::uint8_t root_material_ = 0;
  std::uint8_t soil_classes_ = 0;
  std::uint8_t root_first_ = 0;
};

SpeciesTable build_species_table(const SceneDef& scene);

// The inertia one side of a contact brings to it: a free disk, a non-rotating root element, or an
// immovable body (fixed element, wall).
struct ContactBody {
  double mass_kg = 0;      // 0 = immovable
  bool rotates = true;     // solid disk, I = m r²/2
};

// Masses a contact's modes see: normal (reduced mass), tangential (reduced mass of the contact
// points, rotation included: a free disk contributes 1/m + r²/I = 3/m) and the lighter element.
struct ModeMasses {
  double normal_kg, tangential_kg, lighter_kg;
};
ModeMasses mode_masses(const ContactBody& a, const ContactBody& b);

// Dashpot constants (normal, shear) of a contact with springs kn, ks between `a` and `b` under the
// scene's damping rule; `table` holds Table 1's values for that contact kind.
struct Dashpots {
  double cn_Ns_m, cs_Ns_m;
};
Dashpots dashpot_constants(DampingRule rule, const ContactParams& table, double kn_N_m, double ks_N_m,
                           const ContactBody& a, const ContactBody& b);

// One side of a contact for the layer stiffness rule: a soil layer, the root, or a wall (density 0).
struct Partner {
  double density_kg_m3;
  bool is_soil;
};
// Factor applied to Table 1's springs of a contact between `a` and `b` under the scene's layer
// stiffness rule (1 for the uniform paper bed).
double layer_stiffness_factor(const SceneDef& scene, const Partner& a, const Partner& b);

// Mass of a disk element: a cylinder of the box's thickness (the 2D model's out-of-plane depth).
inline double disk_mass_kg(double radius_m, double density_kg_m3, double thickness_m) {
  return density_kg_m3 * std::numbers::pi * radius_m * radius_m * thickness_m;
}

}  // namespace rootdem
