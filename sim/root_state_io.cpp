// Checkpointing of the root model's state (see sim/world_state_io.hpp for the world's).
#include <algorithm>
#include <cmath>

#include "common/binary_io.hpp"
#include "sim/root_model.hpp"

namespace rootdem {

namespace {

// The ledger's entries in a fixed order (the checkpoint format).
double RootEnergyLedger::* const kLedgerEntries[] = {
    &RootEnergyLedger::precompression_J,       &RootEnergyLedger::stiffening_J,
    &RootEnergyLedger::new_element_J,          &RootEnergyLedger::thickening_J,
    &RootEnergyLedger::added_mass_potential_J, &RootEnergyLedger::driver_work_J,
    &RootEnergyLedger::accretion_kinetic_J,    &RootEnergyLedger::completion_J,
    &RootEnergyLedger::anchoring_kinetic_J,    &RootEnergyLedger::gross_supplied_J};

}  // namespace

void RootModel::write_state(BinaryWriter& out) const {
  out.put_vector(chain_);
  out.put_vector(bond_shear_N_);
  out.put_vector(target_radius_m_);
  out.put_vector(radius_rate_m_s_);
  out.put_vector(contacts_.root);
  out.put_vector(contacts_.soil);
  out.put_vector(contacts_.shear_N);
  out.put_vector(x_at_build_);
  out.put_vector(y_at_build_);
  out.put(radius_growth_since_build_m_);
  out.put<std::uint8_t>(contacts_stale_);
  out.put<std::uint8_t>(growing_);
  out.put<std::uint8_t>(cap_extending_);
  out.put<std::uint8_t>(stalled_);
  out.put(spring_kn_N_m_);
  out.put(last_progress_s_);
  out.put(cap_born_s_);
  out.put(next_spawn_s_);
  out.put(stiffenings_);
  out.put(cap_reaction_sum_N_);
  out.put(cap_reaction_samples_);
  out.put(extending_time_s_);
  out.put(max_stiffness_time_s_);
  out.put(spring_impulse_N_s_);
  out.put(min_bond_ratio_);
  out.put(completed_);
  out.put(element_time_sum_s_);
  out.put(interval_time_sum_s_);
  out.put(interval_completed_);
  for (auto entry : kLedgerEntries) out.put(ledger_.*entry);
  // The last force pass's bond and spring forces: a resumed run's first snapshot (before any step)
  // shows what an uninterrupted run's does.
  out.put_vector(bond_forces_);
  out.put(growth_spring_N_);
}

void RootModel::read_state(BinaryReader& in, const World& world) {
  chain_ = in.get_vector<std::uint32_t>();
  const std::size_t n = chain_.size();
  auto sized = [&](auto& v) {
    v = in.get_vector<typename std::decay_t<decltype(v)>::value_type>();
    if (v.size() != n) in.fail("root arrays of inconsistent length");
  };
  sized(bond_shear_N_);
  sized(target_radius_m_);
  sized(radius_rate_m_s_);
  // Each element's radius moves towards its target at its rate (infinite: at once), so a target
  // within this scene's box and a rate that is not negative keep every radius there (a corrupt
  // file's negative rate once drove a radius to -1e57 m and overflowed the root-soil search).
  const double widest = scene_.box.largest_side_m();
  for (std::size_t k = 0; k < n; ++k)
    if (!(target_radius_m_[k] > 0 && target_radius_m_[k] <= widest) || !(radius_rate_m_s_[k] >= 0))
      in.fail("root radius target or rate out of range");
  contacts_.root = in.get_vector<std::uint32_t>();
  contacts_.soil = in.get_vector<std::uint32_t>();
  contacts_.shear_N = in.get_vector<double>();
  if (contacts_.soil.size() != contacts_.root.size() || contacts_.shear_N.size() != contacts_.root.size())
    in.fail("root contact arrays of inconsistent length");
  x_at_build_ = in.get_vector<double>();
  y_at_build_ = in.get_vector<double>();
  radius_growth_since_build_m_ = in.get<double>();
  contacts_stale_ = in.get<std::uint8_t>() != 0;
  growing_ = in.get<std::uint8_t>() != 0;
  cap_extending_ = in.get<std::uint8_t>() != 0;
  stalled_ = in.get<std::uint8_t>() != 0;
  spring_kn_N_m_ = in.get<double>();
  last_progress_s_ = in.get<double>();
  cap_born_s_ = in.get<double>();
  next_spawn_s_ = in.get<double>();
  stiffenings_ = in.get<std::uint32_t>();
  cap_reaction_sum_N_ = in.get<double>();
  cap_reaction_samples_ = in.get<std::uint64_t>();
  extending_time_s_ = in.get<double>();
  max_stiffness_time_s_ = in.get<double>();
  spring_impulse_N_s_ = in.get<double>();
  min_bond_ratio_ = in.get<double>();
  completed_ = in.get<std::uint32_t>();
  element_time_sum_s_ = in.get<double>();
  interval_time_sum_s_ = in.get<double>();
  interval_completed_ = in.get<std::uint32_t>();
  for (auto entry : kLedgerEntries) ledger_.*entry = in.get<double>();
  bond_forces_ = in.get_vector<RootBondForce>();
  if (bond_forces_.size() > n) in.fail("root bond forces longer than the chain");
  growth_spring_N_ = in.get<double>();
  if (!std::isfinite(growth_spring_N_)) in.fail("non-finite growth spring force");
  // Every index must name an element of this world, as the force and growth code assume
  // (a corrupt file once sent them out of bounds): the chain, root elements; the contacts, in
  // chain order, with soil partners.
  if (!scene_.root.enabled && chain_.empty()) return;
  const auto& flags = world.particles().props.flags;
  if (chain_.size() < 2) in.fail("root chain of fewer than two elements");
  for (const auto i : chain_)
    if (i >= flags.size() || !(flags[i] & kFlagRoot)) in.fail("root chain index out of range");
  std::size_t k = 0;
  for (std::size_t c = 0; c < contacts_.root.size(); ++c) {
    while (k < n && chain_[k] != contacts_.root[c]) ++k;
    if (k == n) in.fail("root contacts out of chain order");
    if (contacts_.soil[c] >= world.soil_count()) in.fail("root contact partner out of range");
  }
}

}  // namespace rootdem
