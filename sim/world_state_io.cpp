#include "sim/world_state_io.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace rootdem {

namespace {
// Bump whenever the layout below changes: containers that embed a world state refuse old ones.
constexpr std::uint32_t kWorldStateFormat = 6;  // 6: the soil time the current list has lasted
}  // namespace

void write_world_state(const World& w, BinaryWriter& out) {
  out.put(kWorldStateFormat);
  const auto& s = w.particles_.state;
  const auto& p = w.particles_.props;
  out.put<std::uint64_t>(w.particles_.size());
  out.put<std::uint32_t>(w.soil_count_);
  for (const auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.w, &s.fx, &s.fy, &s.torque}) out.put_vector(*v);
  for (const auto* v : {&p.radius_m, &p.mass_kg, &p.inv_mass, &p.inv_inertia}) out.put_vector(*v);
  for (const auto* v : {&p.species, &p.material, &p.size_class, &p.flags}) out.put_vector(*v);
  out.put_vector(w.awake_);
  for (const auto& h : w.walls_.shear_N) out.put_vector(h);
  out.put_vector(w.walls_.touching);
  out.put(w.box_.width_m);
  out.put(w.box_.height_m);
  out.put<std::uint8_t>(w.box_.lid);
  out.put_vector(w.pairs_.offset);
  out.put_vector(w.pairs_.partner);
  out.put_vector(w.pairs_.shear_N);
  out.put_vector(w.x_at_build_);
  out.put_vector(w.y_at_build_);
  out.put_vector(w.half_vx_);
  out.put_vector(w.half_vy_);
  out.put_vector(w.half_w_);
  out.put(w.dt_s_);
  out.put(w.gravity_x_);
  out.put(w.gravity_y_);
  out.put(w.time_s_);
  out.put(w.steps_);
  out.put(w.rebuilds_);
  out.put(w.max_disp2_);
  out.put(w.soil_s_since_build_);
  out.put(w.skin_m_);
  out.put<std::uint8_t>(w.rebuild_requested_);
  out.put<std::uint8_t>(w.forces_valid_);
}

void read_world_state(World& w, BinaryReader& in) {
  if (in.get<std::uint32_t>() != kWorldStateFormat) in.fail("world state written by another rootdem version");
  auto& s = w.particles_.state;
  auto& p = w.particles_.props;
  const auto n = in.get<std::uint64_t>();
  if (n > (1ull << 31)) in.fail("element count out of range");
  w.soil_count_ = in.get<std::uint32_t>();
  if (w.soil_count_ > n) in.fail("soil count above element count");
  auto sized = [&](auto& v, std::size_t expect) {
    v = in.get_vector<typename std::decay_t<decltype(v)>::value_type>();
    if (v.size() != expect) in.fail("array of wrong length");
  };
  for (auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.w, &s.fx, &s.fy, &s.torque}) {
    sized(*v, n);
    // No run writes a non-finite state (the runtime guard stops it first); a file that holds one
    // is corrupt, and a NaN position once reached an integer cast (fuzzing).
    for (double value : *v)
      if (!std::isfinite(value)) in.fail("non-finite element state");
  }
  for (auto* v : {&p.radius_m, &p.mass_kg, &p.inv_mass, &p.inv_inertia}) sized(*v, n);
  for (auto* v : {&p.species, &p.material, &p.size_class, &p.flags}) sized(*v, n);
  for (auto sp : p.species)
    if (sp >= w.species_.species().size()) in.fail("species index out of range for this scene");
  // No disk is wider than this scene's box: a radius beyond it (fuzzing gave 1e177 m) overflows the
  // cell arithmetic of every search around the disk.
  const double widest = w.scene_.box.largest_side_m();
  for (double r : p.radius_m)
    if (!(r > 0 && r <= widest)) in.fail("radius out of range for this scene's box");
  sized(w.awake_, n);
  for (auto& h : w.walls_.shear_N) sized(h, n);
  sized(w.walls_.touching, n);
  w.box_.width_m = in.get<double>();
  w.box_.height_m = in.get<double>();
  w.box_.lid = in.get<std::uint8_t>() != 0;
  sized(w.pairs_.offset, w.soil_count_ + 1);
  w.pairs_.partner = in.get_vector<std::uint32_t>();
  sized(w.pairs_.shear_N, w.pairs_.partner.size());
  if (w.pairs_.offset.back() != w.pairs_.partner.size()) in.fail("pair list offsets inconsistent");
  for (std::size_t i = 0; i + 1 < w.pairs_.offset.size(); ++i)
    if (w.pairs_.offset[i] > w.pairs_.offset[i + 1]) in.fail("pair list offsets inconsistent");
  for (auto j : w.pairs_.partner)
    if (j >= w.soil_count_) in.fail("pair partner out of range");
  sized(w.x_at_build_, n);
  sized(w.y_at_build_, n);
  for (const auto* v : {&w.x_at_build_, &w.y_at_build_})  // a NaN here would stop every rebuild
    for (double value : *v)
      if (!std::isfinite(value)) in.fail("non-finite element state");
  w.half_vx_ = in.get_vector<double>();
  w.half_vy_ = in.get_vector<double>();
  w.half_w_ = in.get_vector<double>();
  w.dt_s_ = in.get<double>();
  w.gravity_x_ = in.get<double>();
  w.gravity_y_ = in.get<double>();
  w.time_s_ = in.get<double>();
  w.steps_ = in.get<std::uint64_t>();
  w.rebuilds_ = in.get<std::uint64_t>();
  w.max_disp2_ = in.get<double>();
  w.soil_s_since_build_ = in.get<double>();
  w.skin_m_ = in.get<double>();
  w.rebuild_requested_ = in.get<std::uint8_t>() != 0;
  w.forces_valid_ = in.get<std::uint8_t>() != 0;
  // What sizes the grid and the step must be this scene's (a corrupt file once made the grid
  // overflow); the half-step velocities exist for every element or for none.
  const auto& box = w.scene_.box;
  if (!(w.box_.width_m == box.width_m) || !(w.box_.height_m == box.height_m || w.box_.height_m == box.generation_height_m))
    in.fail("box of another scene");
  // A checkpoint taken during growth holds the growth step (numerics.growth_dt_s), a bed the bed's.
  if (!(w.dt_s_ == w.scene_.numerics.dt_s || w.dt_s_ == w.scene_.numerics.growth_step_s())) in.fail("time step of another scene");
  if (!(w.skin_m_ >= w.scene_.numerics.skin_m && w.skin_m_ <= w.scene_.numerics.max_skin_m)) in.fail("skin out of range");
  if (!std::isfinite(w.gravity_x_) || !std::isfinite(w.gravity_y_) || !std::isfinite(w.max_disp2_) ||
      !(w.soil_s_since_build_ >= 0 && std::isfinite(w.soil_s_since_build_))) in.fail("non-finite step state");
  for (const auto* v : {&w.half_vx_, &w.half_vy_, &w.half_w_})
    if (v->size() != w.half_vx_.size() || (!v->empty() && v->size() != n)) in.fail("half-step velocities of wrong length");
  // Derived data: reverse lists, per-pair buffers, the cell grid as it was at the last rebuild.
  finish_pair_list(w.pairs_, w.soil_count_, w.particles_.props);
  const double rmax = *std::max_element(w.scene_.soil.radii_m.begin(), w.scene_.soil.radii_m.end());
  w.grid_.configure(w.box_.width_m, w.box_.height_m, 2.0 * rmax + w.skin_m_);
  w.grid_.bin(w.x_at_build_, w.y_at_build_, w.soil_count_);
  w.refresh_active();
}

}  // namespace rootdem
