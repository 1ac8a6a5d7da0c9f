#include "sim/snapshot_build.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "sim/contact_law.hpp"

namespace rootdem {

namespace {

constexpr double kMmPerM = 1e3;

// The contact law at the current state without advancing the shear spring (Δt = 0): the force
// the contact carries now, given its history.
ContactForce force_now(const ContactParams& p, double overlap_m, double vn_m_s, double vt_m_s, double shear_history_N) {
  double history = shear_history_N;
  return voigt_contact(p, overlap_m, vn_m_s, vt_m_s, 0.0, history);
}

struct Pair {
  double overlap, vn, vt;
};

// Overlap and relative velocity of j against i along n = (j − i)/|j − i| and t = (−n_y, n_x),
// spins included for elements that rotate (as sim/world_forces.cpp and sim/root_forces.cpp).
Pair pair_state(const ParticleState& s, const ParticleProps& p, std::uint32_t i, std::uint32_t j, bool spin_i) {
  const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
  const double d = std::hypot(dx, dy);
  const double nx = d > 0 ? dx / d : 0.0, ny = d > 0 ? dy / d : -1.0;
  const double dvx = s.vx[j] - s.vx[i], dvy = s.vy[j] - s.vy[i];
  const double spin = (spin_i ? s.w[i] * p.radius_m[i] : 0.0) + s.w[j] * p.radius_m[j];
  return {p.radius_m[i] + p.radius_m[j] - d, dvx * nx + dvy * ny, -dvx * ny + dvy * nx - spin};
}

SnapshotContact contact(std::uint32_t a, std::uint32_t b, ContactKind kind, const ContactForce& f) {
  SnapshotContact c;
  c.a = a;
  c.b = b;
  c.kind = kind;
  c.normal_N = static_cast<float>(f.normal_N);
  c.shear_N = static_cast<float>(f.shear_N);
  return c;
}

void add_soil_contacts(const World& world, Snapshot& snap) {
  const auto& s = world.particles().state;
  const auto& p = world.particles().props;
  const PairList& L = world.pairs();
  for (std::size_t k = 0; k < L.pairs(); ++k) {
    const std::uint32_t i = L.lower[k], j = L.partner[k];
    const Pair g = pair_state(s, p, i, j, true);
    if (g.overlap <= 0) continue;
    const ContactForce f = force_now(world.species().between(p.species[i], p.species[j]), g.overlap, g.vn, g.vt, L.shear_N[k]);
    snap.contacts.push_back(contact(i, j, ContactKind::SoilSoil, f));
  }
}

// Every soil disk a root element touches, found in the world's cell grid; the root model's list
// (candidates within its skin, rebuilt when the root has moved) only supplies the shear history,
// because an element made after the last force pass (a new cap) is not in it yet.
void add_root_contacts(const World& world, const RootModel& root, Snapshot& snap) {
  const auto& s = world.particles().state;
  const auto& p = world.particles().props;
  const CellGrid& grid = world.grid();
  const std::uint32_t nsoil = world.soil_count();
  if (nsoil == 0) return;
  // Before the first rebuild (a world just read from a file) the grid holds nothing: every soil
  // element is then a candidate.
  const bool binned = grid.nx() > 0 && grid.items().size() == nsoil;
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> history;
  const RootSoilContacts& list = root.soil_contacts();
  for (std::size_t k = 0; k < list.root.size(); ++k) history[{list.root[k], list.soil[k]}] = list.shear_N[k];
  double rmax_soil = 0;
  for (std::uint32_t i = 0; i < nsoil; ++i) rmax_soil = std::max(rmax_soil, p.radius_m[i]);
  const double cell_m = binned ? world.box().width_m / grid.nx() : 1.0;
  std::vector<std::uint32_t> touching;
  for (const std::uint32_t a : root.chain()) {
    if (a >= p.size()) continue;
    touching.clear();
    if (!binned) {
      for (std::uint32_t b = 0; b < nsoil; ++b)
        if (pair_state(s, p, a, b, false).overlap > 0) touching.push_back(b);
    } else {
      // The grid was binned at the soil's last rebuild; soil has moved up to half a skin since.
      const double reach = p.radius_m[a] + rmax_soil + 0.5 * world.skin_m();
      // In double first: a state the readers let through with an absurd radius must not overflow
      // the cast (fuzzing); no span need exceed the grid.
      const double cells = std::ceil(reach / cell_m);
      const int widest_span = grid.nx() + grid.ny();
      const int span = cells >= 0 && cells < double(widest_span) ? static_cast<int>(cells) : widest_span;
      const int c = grid.cell_of(s.x[a], s.y[a]);
      const int cx = grid.cell_x(c), cy = grid.cell_y(c);
      for (int yy = std::max(0, cy - span); yy <= std::min(grid.ny() - 1, cy + span); ++yy)
        for (int xx = std::max(0, cx - span); xx <= std::min(grid.nx() - 1, cx + span); ++xx) {
          const int cc = yy * grid.nx() + xx;
          for (std::uint32_t q = grid.start(cc); q < grid.start(cc + 1); ++q) {
            const std::uint32_t b = grid.items()[q];
            if (pair_state(s, p, a, b, false).overlap > 0) touching.push_back(b);
          }
        }
    }
    std::sort(touching.begin(), touching.end());
    for (const std::uint32_t b : touching) {
      const Pair g = pair_state(s, p, a, b, false);  // root elements do not rotate
      const auto h = history.find({a, b});
      const ContactForce f = force_now(world.species().between(p.species[a], p.species[b]), g.overlap, g.vn, g.vt,
                                       h == history.end() ? 0.0 : h->second);
      snap.contacts.push_back(contact(a, b, ContactKind::RootSoil, f));
    }
  }
}

void add_wall_contacts(const World& world, Snapshot& snap) {
  const auto& s = world.particles().state;
  const auto& p = world.particles().props;
  const WallBox& box = world.box();
  const WallHistory& hist = world.wall_history();
  const int walls = box.lid ? 4 : 3;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (int w = 0; w < walls; ++w) {
      const WallPlane plane = wall_plane(box, w, s.x[i], s.y[i]);
      const double overlap = p.radius_m[i] - plane.distance_m;
      if (overlap <= 0) continue;
      // The wall is the immovable partner, along n = −(inward normal), as in the force pass.
      const double nx = -plane.nx, ny = -plane.ny;
      const double vn = -(s.vx[i] * nx + s.vy[i] * ny);
      const double vt = s.vx[i] * ny - s.vy[i] * nx - s.w[i] * p.radius_m[i];
      const auto& h = hist.shear_N[static_cast<std::size_t>(w)];
      const ContactForce f = force_now(world.species().with_wall(p.species[i]), overlap, vn, vt, i < h.size() ? h[i] : 0.0);
      snap.contacts.push_back(contact(i, static_cast<std::uint32_t>(w), ContactKind::Wall, f));
    }
}

}  // namespace

Snapshot make_snapshot(const World& world, const RootModel* root, const SnapshotClock& clock) {
  Snapshot snap;
  snap.t_sim_s = clock.t_sim_s;
  snap.t_exp_h = clock.t_exp_h;
  snap.box_width_mm = world.box().width_m * kMmPerM;
  snap.box_height_mm = world.box().height_m * kMmPerM;
  snap.surface_y_mm = clock.surface_y_m * kMmPerM;
  if (clock.interface_y_m) snap.interface_y_mm = *clock.interface_y_m * kMmPerM;
  snap.thickness_mm = world.scene().box.thickness_m * kMmPerM;
  const auto& s = world.particles().state;
  const auto& p = world.particles().props;
  snap.disks.resize(world.particles().size());
  for (std::size_t i = 0; i < snap.disks.size(); ++i) {
    const bool is_root = p.flags[i] & kFlagRoot;
    SnapshotDisk& d = snap.disks[i];
    d.x_mm = s.x[i] * kMmPerM;
    d.y_mm = s.y[i] * kMmPerM;
    d.radius_mm = p.radius_m[i] * kMmPerM;
    d.kind = is_root ? DiskKind::Root : DiskKind::Soil;
    d.layer = static_cast<std::uint8_t>(is_root ? 0 : p.material[i]);
    d.size_class = p.size_class[i];
    d.vx_mm_s = static_cast<float>(s.vx[i] * kMmPerM);
    d.vy_mm_s = static_cast<float>(s.vy[i] * kMmPerM);
    d.spin_rad_s = static_cast<float>(s.w[i]);
    d.mass_kg = p.mass_kg[i];
  }
  add_soil_contacts(world, snap);
  if (root) add_root_contacts(world, *root, snap);
  add_wall_contacts(world, snap);
  if (root) {
    snap.root_chain.assign(root->chain().begin(), root->chain().end());
    // A bond made after the last force pass (a cap spawned in this step) has no force yet: 0.
    const auto& bonds = root->bond_forces();
    snap.root_bonds.assign(snap.root_chain.size(), SnapshotBond{});
    for (std::size_t k = 1; k < snap.root_bonds.size() && k < bonds.size(); ++k)
      snap.root_bonds[k] = {static_cast<float>(bonds[k].normal_N), static_cast<float>(bonds[k].shear_N)};
    snap.growth_spring_force_N = root->growth_spring_force_N();
  }
  return snap;
}

}  // namespace rootdem
