#pragma once
// LAMMPS data files of granular beds (read_data / write_data, `atom_style sphere`, 2D, `units si`):
// the one reader and the one writer of the format in rootdem.
//
// The layout (LAMMPS manual, read_data): a title line; header lines "N atoms", "N atom types",
// "lo hi xlo xhi" (and y, z); then sections, each a keyword line, a blank line and one line per
// atom. `atom_style sphere` Atoms lines are "id type diameter density x y z [ix iy iz]" and its
// Velocities lines "id vx vy vz wx wy wz". Text after '#' is a comment.
//
// Mass: atom_style sphere stores a density, and read_data sets every atom's mass to
// density · 4/3·π·r³ even when `dimension 2` (only `set density/disc` uses the disk area). A
// rootdem element is a disk of thickness t with m = ρ·π·r²·t, so the writer stores the density
// m / (4/3·π·r³) that gives LAMMPS the same mass (sphere_density_for_mass).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rootdem {

struct LammpsAtom {
  std::int64_t id = 0;
  int type = 1;
  double diameter_m = 0;
  double density_kg_m3 = 0;   // as LAMMPS stores it: mass / (4/3·π·r³)
  double x_m = 0, y_m = 0, z_m = 0;
  int ix = 0, iy = 0, iz = 0; // image flags (0 unless written)
  friend bool operator==(const LammpsAtom&, const LammpsAtom&) = default;
};

struct LammpsVelocity {
  double vx_m_s = 0, vy_m_s = 0, vz_m_s = 0;
  double wx_rad_s = 0, wy_rad_s = 0, wz_rad_s = 0;  // angular velocity, counter-clockwise positive
  friend bool operator==(const LammpsVelocity&, const LammpsVelocity&) = default;
};

struct LammpsData {
  std::string title;
  int atom_types = 1;
  double xlo_m = 0, xhi_m = 0, ylo_m = 0, yhi_m = 0, zlo_m = -0.5, zhi_m = 0.5;
  std::vector<LammpsAtom> atoms;            // in file order
  std::vector<LammpsVelocity> velocities;   // empty (no Velocities section) or one per atom, same order
  std::vector<std::string> comments;        // header comment lines the writer adds after the title
};

// Mass LAMMPS gives an atom_style sphere atom on read_data.
double sphere_mass_kg(double diameter_m, double density_kg_m3);
// The density to write so that read_data gives the atom `mass_kg`.
double sphere_density_for_mass(double mass_kg, double diameter_m);

// Parses a data file's text; `name` names it in messages. Throws InputError ("NAME:LINE: what")
// for anything it cannot take exactly: a tilted box, a non-sphere Atoms style, atom counts or ids
// that do not match, non-finite or non-positive diameters and densities, 3D atoms (z ≠ 0).
LammpsData parse_lammps_data(std::string_view text, const std::string& name);
LammpsData read_lammps_data(const std::filesystem::path& path);

// Writes every number with %.17g, so each double comes back bit for bit; the file appears under
// its name only once complete.
std::string format_lammps_data(const LammpsData& data);
void write_lammps_data(const LammpsData& data, const std::filesystem::path& path);

}  // namespace rootdem
