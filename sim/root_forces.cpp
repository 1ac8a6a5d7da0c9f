// Forces of the root model: root–soil contacts (the soil law), the bonds along the chain and the
// chain's bending joints; the elastic energy they hold and the root–soil overlaps.
#include <algorithm>
#include <cmath>

#include "sim/contact_law.hpp"
#include "sim/root_bending_law.hpp"
#include "sim/root_bond_law.hpp"
#include "sim/root_model.hpp"

namespace rootdem {

namespace {

// Geometry of the segment from a to b (unit normal a→b, distance, relative velocity components).
struct Segment {
  double d, nx, ny, vn, vt;
};

Segment segment(const ParticleState& s, std::uint32_t a, std::uint32_t b) {
  const double dx = s.x[b] - s.x[a], dy = s.y[b] - s.y[a];
  const double d = std::hypot(dx, dy);
  const double nx = d > 0 ? dx / d : 0.0, ny = d > 0 ? dy / d : -1.0;
  const double dvx = s.vx[b] - s.vx[a], dvy = s.vy[b] - s.vy[a];
  return {d, nx, ny, dvx * nx + dvy * ny, -dvx * ny + dvy * nx};
}

ContactBody root_body(const ParticleProps& p, std::uint32_t i) {
  return {p.inv_mass[i] == 0 ? 0.0 : p.mass_kg[i], false};
}

}  // namespace

void RootModel::rebuild_soil_contacts(World& world) {
  const auto& s = world.particles().state;
  const auto& p = world.particles().props;
  const CellGrid& grid = world.grid();
  const double skin = 2.0 * world.skin_m();  // see add_forces for why twice the soil skin
  x_at_build_.resize(chain_.size());
  y_at_build_.resize(chain_.size());
  for (std::size_t k = 0; k < chain_.size(); ++k) {
    x_at_build_[k] = s.x[chain_[k]];
    y_at_build_[k] = s.y[chain_[k]];
  }
  radius_growth_since_build_m_ = 0;
  contacts_stale_ = false;
  if (world.soil_count() == 0 || grid.nx() == 0) {
    contacts_ = {};
    return;
  }
  const double rmax_soil = *std::max_element(scene_.soil.radii_m.begin(), scene_.soil.radii_m.end());
  const double rmax_root = *std::max_element(scene_.root.zone_diameters_m.begin(), scene_.root.zone_diameters_m.end()) / 2;
  // The grid was binned at the soil's last rebuild; soil has moved up to half a skin since.
  const double reach = rmax_soil + rmax_root + skin + 0.5 * world.skin_m();
  const double cell_m = world.box().width_m / grid.nx();
  const int span = static_cast<int>(std::ceil(reach / cell_m));
  RootSoilContacts fresh;
  std::size_t old = 0;
  for (const std::uint32_t a : chain_) {
    const int c = grid.cell_of(s.x[a], s.y[a]);
    const int cx = grid.cell_x(c), cy = grid.cell_y(c);
    const std::size_t first = fresh.soil.size();
    for (int yy = std::max(0, cy - span); yy <= std::min(grid.ny() - 1, cy + span); ++yy)
      for (int xx = std::max(0, cx - span); xx <= std::min(grid.nx() - 1, cx + span); ++xx) {
        const int cc = yy * grid.nx() + xx;
        for (std::uint32_t q = grid.start(cc); q < grid.start(cc + 1); ++q) {
          const std::uint32_t b = grid.items()[q];
          const double dx = s.x[b] - s.x[a], dy = s.y[b] - s.y[a];
          const double range = p.radius_m[a] + p.radius_m[b] + skin;
          if (dx * dx + dy * dy < range * range) fresh.soil.push_back(b);
        }
      }
    std::sort(fresh.soil.begin() + static_cast<std::ptrdiff_t>(first), fresh.soil.end());
    for (std::size_t k = first; k < fresh.soil.size(); ++k) {
      fresh.root.push_back(a);
      // Carry the shear history of contacts that persist (both lists are ordered by root, soil).
      while (old < contacts_.root.size() &&
             (contacts_.root[old] < a || (contacts_.root[old] == a && contacts_.soil[old] < fresh.soil[k])))
        ++old;
      const bool same = old < contacts_.root.size() && contacts_.root[old] == a && contacts_.soil[old] == fresh.soil[k];
      fresh.shear_N.push_back(same ? contacts_.shear_N[old] : 0.0);
    }
  }
  contacts_ = std::move(fresh);
}

void RootModel::add_forces(World& world) {
  if (chain_.empty()) return;
  // The list holds pairs within twice the soil skin. Soil can move up to a whole soil skin relative
  // to where it was at the search (half a skin either side of the soil's own rebuild), so the list
  // stays complete while the root has moved, or thickened, by less than one soil skin.
  if (!contacts_stale_) {
    const auto& s = world.particles().state;
    double worst = 0;
    for (std::size_t k = 0; k < chain_.size() && k < x_at_build_.size(); ++k)
      worst = std::max(worst, std::hypot(s.x[chain_[k]] - x_at_build_[k], s.y[chain_[k]] - y_at_build_[k]));
    if (x_at_build_.size() != chain_.size() || worst + radius_growth_since_build_m_ >= world.skin_m())
      contacts_stale_ = true;
  }
  // A control variant of the validation report: the root passes through the soil untouched.
  if (scene_.controls.root_soil_contacts) {
    if (contacts_stale_) rebuild_soil_contacts(world);
    apply_soil_contacts(world);
  }
  apply_bonds(world);
  apply_bending(world);
}

void RootModel::apply_soil_contacts(World& world) {
  auto& s = world.particles().state;
  const auto& p = world.particles().props;
  const auto& table = world.species();
  const double dt = world.dt_s();
  const std::uint32_t cap = chain_.back();
  // With multi-rate stepping the soil takes the mean of the root's n pushes in its one step.
  const double w = world.soil_force_weight();
  double cap_fx = 0, cap_fy = 0;
  for (std::size_t c = 0; c < contacts_.root.size(); ++c) {
    const std::uint32_t a = contacts_.root[c], b = contacts_.soil[c];
    const Segment g = segment(s, a, b);
    const double overlap = p.radius_m[a] + p.radius_m[b] - g.d;
    // Root elements never rotate: only the soil's spin enters the contact point's velocity.
    const double vt = g.vt - s.w[b] * p.radius_m[b];
    const ContactForce f = voigt_contact(table.between(p.species[a], p.species[b]), overlap, g.vn, vt, dt, contacts_.shear_N[c]);
    const double fx = -f.normal_N * g.nx - f.shear_N * g.ny;
    const double fy = -f.normal_N * g.ny + f.shear_N * g.nx;
    s.fx[a] += fx;
    s.fy[a] += fy;
    s.fx[b] -= w * fx;
    s.fy[b] -= w * fy;
    s.torque[b] += w * (p.radius_m[b] * f.shear_N);  // the moment acts on the soil element only
    if (a == cap) {
      cap_fx += fx;
      cap_fy += fy;
    }
  }
  if (growing_) {
    const Tip t = tip(world);
    // Fig. 10's root-cap reaction: the soil's push on the cap against the elongation direction.
    cap_reaction_sum_N_ += -(cap_fx * t.dir_x + cap_fy * t.dir_y);
    ++cap_reaction_samples_;
  }
}

void RootModel::apply_bonds(World& world) {
  auto& s = world.particles().state;
  const auto& p = world.particles().props;
  const auto& rr = scene_.contacts.root_root;
  const auto rule = scene_.contacts.damping;
  const double dt = world.dt_s();
  const std::size_t n = chain_.size();
  bond_forces_.resize(n);
  growth_spring_N_ = 0;
  for (std::size_t k = 1; k < n; ++k) {
    const std::uint32_t a = chain_[k - 1], b = chain_[k];
    const Segment g = segment(s, a, b);
    const bool growth = cap_extending_ && k == n - 1;
    const double kn = growth ? spring_kn_N_m_ : rr.kn_N_m;
    const Dashpots c = dashpot_constants(rule, rr, kn, rr.ks_N_m, root_body(p, a), root_body(p, b));
    const double en = growth ? growth_spring(kn, scene_.root.spring_natural_length_m, g.d)
                             : bond_normal_spring(kn, p.radius_m[a], p.radius_m[b], g.d);
    if (!growth && growing_) min_bond_ratio_ = std::min(min_bond_ratio_, g.d / bond_rest_length(p.radius_m[a], p.radius_m[b]));
    const double fn = en - c.cn_Ns_m * g.vn;
    const double fs = bond_shear(rr.ks_N_m, c.cs_Ns_m, g.vt, dt, bond_shear_N_[k]);
    bond_forces_[k] = {fn, -fs};
    if (growth) growth_spring_N_ = en;  // the spring's own term, without its dashpot
    // The growth spring pushes the new cap and, equally and oppositely, its neighbour (paper 1.2.1).
    // Option: with growth_reaction = "origin" the push on the neighbour is left out and the spring
    // acts as a driver whose work is booked as supplied energy.
    const bool one_sided = growth && scene_.root.reaction_on_origin;
    const double fn_a = one_sided ? 0.0 : fn;
    s.fx[a] += -fn_a * g.nx - fs * g.ny;
    s.fy[a] += -fn_a * g.ny + fs * g.nx;
    s.fx[b] -= -fn * g.nx - fs * g.ny;
    s.fy[b] -= -fn * g.ny + fs * g.nx;
    if (one_sided) book(ledger_, &RootEnergyLedger::driver_work_J, fn * (s.vx[b] * g.nx + s.vy[b] * g.ny) * dt);
  }
}

double RootModel::bending_stiffness(const ParticleProps& p, std::size_t k) const {
  // k_θ = EI / L_rest at the joint of bonds k−1→k and k→k+1, L_rest the mean of their eq. (10) rest
  // lengths (the growth spring's bond counts with the rest length it will have once complete).
  const double ei = scene_.root.bending_stiffness_N_m2;
  if (!(ei > 0)) return 0.0;
  const double r0 = p.radius_m[chain_[k - 1]], r1 = p.radius_m[chain_[k]], r2 = p.radius_m[chain_[k + 1]];
  const double rest = 0.5 * (bond_rest_length(r0, r1) + bond_rest_length(r1, r2));
  return ei / rest;
}

RootModel::CapJoint RootModel::cap_joint(const ParticleState& s) const {
  // The new element grows into the root: the joint between the old cap's bond and the extending
  // spring stiffens with the spring's extension, k_θ·σ² with σ = (d − d_c)/(d_e − d_c) in [0, 1],
  // so a cap just made inside its parent (d = d_c) can be turned freely by the soil (paper 1.2.1:
  // the contacts set the direction of rebound), and the joint is whole, with no jump, once the
  // element completes. Over a bond d long the joint's lateral stiffness on the cap is k_θ·σ²/d²,
  // never above the completed element's k_θ/d_e².
  const auto& r = scene_.root;
  const std::uint32_t a = chain_[chain_.size() - 2], b = chain_.back();
  const double d = std::hypot(s.x[b] - s.x[a], s.y[b] - s.y[a]);
  const double span = r.extended_length_m - r.precompressed_length_m;
  const double sigma = std::clamp((d - r.precompressed_length_m) / span, 0.0, 1.0);
  const bool ramping = sigma > 0 && sigma < 1;
  return {d, sigma * sigma, ramping ? 2 * sigma / span : 0.0};
}

void RootModel::apply_bending(World& world) {
  if (!(scene_.root.bending_stiffness_N_m2 > 0)) return;
  auto& s = world.particles().state;
  const auto& p = world.particles().props;
  const std::size_t n = chain_.size();
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const std::uint32_t a = chain_[k - 1], b = chain_[k], c = chain_[k + 1];
    const double k_theta = bending_stiffness(p, k);
    const bool at_cap = cap_extending_ && k + 2 == n;
    const CapJoint cj = at_cap ? cap_joint(s) : CapJoint{};
    const BendingForces f = bending_forces(k_theta * cj.scale, s.x[b] - s.x[a], s.y[b] - s.y[a], s.x[c] - s.x[b],
                                           s.y[c] - s.y[b]);
    const std::uint32_t who[3] = {a, b, c};
    for (int q = 0; q < 3; ++q) {
      s.fx[who[q]] += f.fx[q];
      s.fy[who[q]] += f.fy[q];
    }
    if (at_cap && cj.dscale_dd > 0 && cj.d > 0) {
      // U = ½·k_θ·σ(d)²·θ² also depends on the spring's length: its force −∂U/∂d acts along the
      // growth bond, equal and opposite on the two elements, so the joint stays conservative.
      const double fr = -0.5 * k_theta * cj.dscale_dd * f.theta_rad * f.theta_rad;
      const double ux = (s.x[c] - s.x[b]) / cj.d, uy = (s.y[c] - s.y[b]) / cj.d;
      s.fx[c] += fr * ux;
      s.fy[c] += fr * uy;
      s.fx[b] -= fr * ux;
      s.fy[b] -= fr * uy;
    }
  }
}

double RootModel::chain_elastic_J(const World& world) const {
  const auto& s = world.particles().state;
  const auto& p = world.particles().props;
  const auto& rr = scene_.contacts.root_root;
  double e = 0;
  const std::size_t n = chain_.size();
  for (std::size_t k = 1; k < n; ++k) {
    const std::uint32_t a = chain_[k - 1], b = chain_[k];
    const double d = std::hypot(s.x[b] - s.x[a], s.y[b] - s.y[a]);
    const bool growth = cap_extending_ && k == n - 1;
    // A growth spring whose reaction goes to the origin is a driver, counted by its work instead.
    const bool driver = growth && scene_.root.reaction_on_origin;
    const double stretch = growth ? scene_.root.spring_natural_length_m - d : bond_rest_length(p.radius_m[a], p.radius_m[b]) - d;
    if (!driver) e += 0.5 * (growth ? spring_kn_N_m_ : rr.kn_N_m) * stretch * stretch;
    if (rr.ks_N_m > 0) e += 0.5 * bond_shear_N_[k] * bond_shear_N_[k] / rr.ks_N_m;
  }
  if (scene_.root.bending_stiffness_N_m2 > 0)
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const std::uint32_t a = chain_[k - 1], b = chain_[k], c = chain_[k + 1];
      const double theta = turning_angle(s.x[b] - s.x[a], s.y[b] - s.y[a], s.x[c] - s.x[b], s.y[c] - s.y[b]);
      const double scale = cap_extending_ && k + 2 == n ? cap_joint(s).scale : 1.0;
      e += bending_energy(bending_stiffness(p, k) * scale, theta);
    }
  const auto& table = world.species();
  for (std::size_t c = 0; c < contacts_.root.size(); ++c) {
    const std::uint32_t a = contacts_.root[c], b = contacts_.soil[c];
    const double overlap = p.radius_m[a] + p.radius_m[b] - std::hypot(s.x[b] - s.x[a], s.y[b] - s.y[a]);
    if (overlap <= 0) continue;
    const ContactParams& cp = table.between(p.species[a], p.species[b]);
    e += 0.5 * cp.kn_N_m * overlap * overlap;
    if (cp.ks_N_m > 0) e += 0.5 * contacts_.shear_N[c] * contacts_.shear_N[c] / cp.ks_N_m;
  }
  return e;
}

double RootModel::stored_energy_J(const World& world) const { return chain_elastic_J(world); }

RootModel::WorstOverlap RootModel::worst_soil_overlap(const World& world) const {
  // The control variant whose root passes through the soil untouched overlaps it by design.
  if (!scene_.controls.root_soil_contacts) return {};
  const auto& s = world.particles().state;
  const auto& p = world.particles().props;
  WorstOverlap worst;
  for (std::size_t c = 0; c < contacts_.root.size(); ++c) {
    const std::uint32_t a = contacts_.root[c], b = contacts_.soil[c];
    const double overlap = p.radius_m[a] + p.radius_m[b] - std::hypot(s.x[b] - s.x[a], s.y[b] - s.y[a]);
    const double frac = overlap / std::min(p.radius_m[a], p.radius_m[b]);
    if (frac > worst.fraction) worst = {frac, a, b};
  }
  return worst;
}

}  // namespace rootdem
