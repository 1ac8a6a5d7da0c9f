#include "sim/root_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/root_bond_law.hpp"
#include "sim/soil_generation.hpp"
#include "sim/species.hpp"

namespace rootdem {

RootModel::RootModel(const SceneDef& scene) : scene_(scene) {}

std::uint8_t RootModel::zone_of_position(std::size_t from_cap) const {
  const auto& z = scene_.root.zone_elements;
  if (from_cap < z[0]) return 0;
  if (from_cap < static_cast<std::size_t>(z[0]) + z[1]) return 1;
  return 2;
}

std::vector<Disk> RootModel::initial_disks(const SceneDef& scene) {
  RootModel probe(scene);
  const auto& r = scene.root;
  std::vector<Disk> disks;
  const std::size_t n = r.initial_elements;
  double y = r.n0_y_m;
  double prev_r = 0;
  for (std::size_t k = 0; k < n; ++k) {
    // N0 is the mature origin (2 mm); the rest take the zone their distance from the cap gives.
    const std::uint8_t zone = k == 0 ? 2 : probe.zone_of_position(n - 1 - k);
    const double radius = r.zone_diameters_m[zone] / 2;
    if (k > 0) y -= bond_rest_length(prev_r, radius);
    disks.push_back({r.n0_x_m, y, radius});
    prev_r = radius;
  }
  return disks;
}

void RootModel::create_initial_chain(World& world) {
  const auto disks = initial_disks(scene_);
  const std::size_t n = disks.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint8_t zone = k == 0 ? 2 : zone_of_position(n - 1 - k);
    const std::uint32_t i = world.add_root(disks[k].x_m, disks[k].y_m, disks[k].r_m, zone, k == 0);
    // The soil settles around the initial root, so it is held in place until growth starts.
    world.particles().props.flags[i] |= kFlagFixed;
    world.particles().refresh_inverse(i);
    chain_.push_back(i);
    target_radius_m_.push_back(disks[k].r_m);
    radius_rate_m_s_.push_back(0.0);
    bond_shear_N_.push_back(0.0);  // bond_shear_N_[0] is unused: N0 has no predecessor
  }
  bond_forces_.assign(n, {});
  contacts_stale_ = true;
}

void RootModel::start_growth(World& world) {
  auto& parts = world.particles();
  for (std::size_t k = 1; k < chain_.size(); ++k) {
    parts.props.flags[chain_[k]] &= static_cast<std::uint8_t>(~kFlagFixed);
    parts.refresh_inverse(chain_[k]);
  }
  growing_ = true;
  cap_extending_ = false;
  // With a supply limit the first element comes once one element's worth has been delivered.
  next_spawn_s_ = world.time_s() + spawn_interval_s();
  contacts_stale_ = true;
}

double RootModel::spawn_interval_s() const {
  // Supply limit: once the zones behind it have thickened, each element adds one mature spacing to
  // the root, so one element per (mature spacing / limit) grows the root at most that fast.
  const double limit = scene_.root.supply_limit_m_s;
  if (!(limit > 0)) return 0.0;
  const double mature = scene_.root.zone_diameters_m[2] / 2;
  return bond_rest_length(mature, mature) / limit;
}

double RootModel::growth_spring_force_N() const {
  return cap_extending_ && bond_forces_.size() == chain_.size() && chain_.size() > 1 ? growth_spring_N_ : 0.0;
}

double RootModel::length_m(const World& world) const {
  const auto& s = world.particles().state;
  double len = 0;
  for (std::size_t k = 1; k < chain_.size(); ++k)
    len += std::hypot(s.x[chain_[k]] - s.x[chain_[k - 1]], s.y[chain_[k]] - s.y[chain_[k - 1]]);
  return len;
}

RootModel::Tip RootModel::tip(const World& world) const {
  const auto& s = world.particles().state;
  // The elongation direction is the last bond N_r → N_c (the growth spring's axis), or, when the
  // scene sets a direction span, the root's axis over that length behind the cap.
  const std::uint32_t cap = chain_.back();
  std::size_t back = chain_.size() - 2;
  while (back > 0 && std::hypot(s.x[cap] - s.x[chain_[back]], s.y[cap] - s.y[chain_[back]]) < scene_.root.direction_span_m)
    --back;
  const std::uint32_t prev = chain_[back];
  double dx = s.x[cap] - s.x[prev], dy = s.y[cap] - s.y[prev];
  const double d = std::hypot(dx, dy);
  if (d > 0) {
    dx /= d;
    dy /= d;
  } else {
    dx = 0;
    dy = -1;
  }
  const double r = world.particles().props.radius_m[cap];
  return {s.x[cap] + r * dx, s.y[cap] + r * dy, dx, dy};
}

double RootModel::take_mean_cap_reaction() {
  const double mean = cap_reaction_samples_ ? cap_reaction_sum_N_ / double(cap_reaction_samples_) : 0.0;
  cap_reaction_sum_N_ = 0;
  cap_reaction_samples_ = 0;
  return mean;
}

double RootModel::take_mean_element_time() {
  const double mean = interval_completed_ ? interval_time_sum_s_ / double(interval_completed_) : 0.0;
  interval_time_sum_s_ = 0;
  interval_completed_ = 0;
  return mean;
}

void RootModel::after_step(World& world) {
  if (!growing_) return;
  const auto& s = world.particles().state;
  const auto& r = scene_.root;
  const double t = world.time_s();
  thicken(world);
  if (cap_extending_) {
    extending_time_s_ += world.dt_s();
    spring_impulse_N_s_ += growth_spring_force_N() * world.dt_s();
    if (spring_kn_N_m_ >= r.max_virtual_spring_kn_N_m) max_stiffness_time_s_ += world.dt_s();
  }
  if (cap_extending_) {
    const std::uint32_t cap = chain_.back(), prev = chain_[chain_.size() - 2];
    const double d = std::hypot(s.x[cap] - s.x[prev], s.y[cap] - s.y[prev]);
    const double stretch = r.spring_natural_length_m - d;
    if (d >= r.extended_length_m) {
      // The element is complete: its bond follows eq. (10) from now on. What the spring still held
      // beyond the bond's energy at this length leaves the ledger.
      const auto& p = world.particles().props;
      const double bond = 0.5 * scene_.contacts.root_root.kn_N_m *
                          std::pow(bond_rest_length(p.radius_m[prev], p.radius_m[cap]) - d, 2);
      book(ledger_, &RootEnergyLedger::completion_J, bond - 0.5 * spring_kn_N_m_ * stretch * stretch);
      cap_extending_ = false;
      stalled_ = false;
      ++completed_;
      ++interval_completed_;
      element_time_sum_s_ += t - cap_born_s_;
      interval_time_sum_s_ += t - cap_born_s_;
    } else if (t - last_progress_s_ >= r.stall_time_s) {
      if (spring_kn_N_m_ < r.max_virtual_spring_kn_N_m) {
        const double k_new = std::min(spring_kn_N_m_ * r.stiffening_factor, r.max_virtual_spring_kn_N_m);
        if (!r.reaction_on_origin)
          book(ledger_, &RootEnergyLedger::stiffening_J, 0.5 * (k_new - spring_kn_N_m_) * stretch * stretch);
        spring_kn_N_m_ = k_new;
        ++stiffenings_;
      } else {
        stalled_ = true;
      }
      last_progress_s_ = t;
    }
  }
  if (!cap_extending_ && t >= next_spawn_s_ - 1e-12 * std::max(1.0, t)) spawn_cap(world);
}

void RootModel::spawn_cap(World& world) {
  const auto& r = scene_.root;
  const Tip dir = tip(world);
  const std::uint32_t cap = chain_.back();
  const double elastic_before = chain_elastic_J(world);
  const double radius = r.zone_diameters_m[0] / 2;
  auto& s = world.particles().state;
  const double x = s.x[cap] + r.precompressed_length_m * dir.dir_x;
  const double y = s.y[cap] + r.precompressed_length_m * dir.dir_y;
  const std::uint32_t i = world.add_root(x, y, radius, 0, false);
  // The new mass is accreted at rest: the new cap and its parent share the parent's momentum, so
  // the chain's momentum is unchanged and kinetic energy ½·m_p·v²·(1 − m_p/(m_p + m_new)) is lost.
  auto& p = world.particles().props;
  const double mp = p.mass_kg[cap], mn = p.mass_kg[i];
  const double v2 = s.vx[cap] * s.vx[cap] + s.vy[cap] * s.vy[cap];
  const double share = mp / (mp + mn);
  s.vx[cap] *= share;
  s.vy[cap] *= share;
  s.vx[i] = s.vx[cap];
  s.vy[i] = s.vy[cap];
  chain_.push_back(i);
  bond_shear_N_.push_back(0.0);
  // No bond_forces_ entry yet: the new bond has not been through a force pass (the snapshot and
  // growth_spring_force_N() say so until the next step).
  target_radius_m_.push_back(radius);
  radius_rate_m_s_.push_back(0.0);
  cap_extending_ = true;
  spring_kn_N_m_ = r.virtual_spring_kn_N_m;
  last_progress_s_ = cap_born_s_ = world.time_s();
  next_spawn_s_ = world.time_s() + spawn_interval_s();
  // The new element's soil contacts act from this step on: find them now, so the ledger sees them.
  rebuild_soil_contacts(world);
  const double stretch = r.spring_natural_length_m - r.precompressed_length_m;
  // A one-sided spring (growth_reaction = "origin") is a driver, booked by its work, not its energy.
  const double spring = r.reaction_on_origin ? 0.0 : 0.5 * spring_kn_N_m_ * stretch * stretch;
  book(ledger_, &RootEnergyLedger::precompression_J, spring);
  book(ledger_, &RootEnergyLedger::new_element_J, chain_elastic_J(world) - elastic_before - spring);
  book(ledger_, &RootEnergyLedger::added_mass_potential_J, -mn * (world.gravity_x() * x + world.gravity_y() * y));
  book(ledger_, &RootEnergyLedger::accretion_kinetic_J, 0.5 * (mp + mn) * v2 * share * share - 0.5 * mp * v2);
  update_zones(world);
}

void RootModel::update_zones(World& world) {
  const auto& r = scene_.root;
  auto& p = world.particles().props;
  const std::size_t n = chain_.size();
  for (std::size_t k = 1; k < n; ++k) {
    const std::uint8_t zone = zone_of_position(n - 1 - k);
    const double target = r.zone_diameters_m[zone] / 2;
    if (target == target_radius_m_[k]) continue;
    target_radius_m_[k] = target;
    const double change = std::fabs(target - p.radius_m[chain_[k]]);
    radius_rate_m_s_[k] = r.zone_transition_s > 0 ? change / r.zone_transition_s : INFINITY;
    p.size_class[chain_[k]] = zone;
    p.species[chain_[k]] = world.species().root_species(zone, false);
  }
}

void RootModel::thicken(World& world) {
  auto& parts = world.particles();
  auto& s = parts.state;
  const double dt = world.dt_s();
  bool any = false;
  for (std::size_t k = 1; k < chain_.size() && !any; ++k) any = parts.props.radius_m[chain_[k]] != target_radius_m_[k];
  if (!any) return;
  const double elastic_before = chain_elastic_J(world);
  const double gx = world.gravity_x(), gy = world.gravity_y();
  double largest = 0, potential = 0, kinetic = 0, anchored = 0;
  for (std::size_t k = 1; k < chain_.size(); ++k) {
    const std::uint32_t i = chain_[k];
    const double now = parts.props.radius_m[i], target = target_radius_m_[k];
    if (now == target) continue;
    const double step = std::min(radius_rate_m_s_[k] * dt, std::fabs(target - now));
    const double next = target > now ? now + step : now - step;
    const double m = parts.props.mass_kg[i];
    const double m_new = disk_mass_kg(next, scene_.root.density_kg_m3, scene_.box.thickness_m);
    const bool moving = parts.props.inv_mass[i] > 0;
    if (moving) {
      // Added mass is accreted at rest: the element keeps its momentum (v' = m v / m'). Mass that
      // leaves a thinning element leaves at the element's velocity.
      const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
      const double scale = m_new > m ? m / m_new : 1.0;
      kinetic += 0.5 * m_new * v2 * scale * scale - 0.5 * m * v2;
      potential -= (m_new - m) * (gx * s.x[i] + gy * s.y[i]);
      s.vx[i] *= scale;
      s.vy[i] *= scale;
    }
    parts.props.radius_m[i] = next;
    parts.props.mass_kg[i] = m_new;
    if (next == target && scene_.root.anchor_mature && parts.props.size_class[i] == 2 && moving) {
      // Option: a mature element is anchored like N0 (as root hairs would). Its kinetic and gravity
      // energy leave the world's sum (a fixed element has none).
      anchored -= 0.5 * m_new * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]) - m_new * (gx * s.x[i] + gy * s.y[i]);
      parts.props.flags[i] |= kFlagFixed;
      s.vx[i] = s.vy[i] = 0;
    }
    parts.refresh_inverse(i);
    largest = std::max(largest, step);
  }
  radius_growth_since_build_m_ += largest;
  book(ledger_, &RootEnergyLedger::thickening_J, chain_elastic_J(world) - elastic_before);
  book(ledger_, &RootEnergyLedger::added_mass_potential_J, potential);
  book(ledger_, &RootEnergyLedger::accretion_kinetic_J, kinetic);
  book(ledger_, &RootEnergyLedger::anchoring_kinetic_J, anchored);
}

void RootModel::on_soil_permuted(const std::vector<std::uint32_t>& new_index) {
  for (auto& b : contacts_.soil) b = new_index[b];
  // Keep the contacts ordered by (root, soil) for the history merge at the next search.
  std::vector<std::size_t> order(contacts_.root.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return contacts_.root[a] != contacts_.root[b] ? contacts_.root[a] < contacts_.root[b]
                                                  : contacts_.soil[a] < contacts_.soil[b];
  });
  RootSoilContacts sorted;
  for (auto k : order) {
    sorted.root.push_back(contacts_.root[k]);
    sorted.soil.push_back(contacts_.soil[k]);
    sorted.shear_N.push_back(contacts_.shear_N[k]);
  }
  contacts_ = std::move(sorted);
}

void RootModel::on_soil_rebuilt(World&) { contacts_stale_ = true; }

}  // namespace rootdem
