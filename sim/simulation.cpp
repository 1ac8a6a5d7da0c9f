#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "common/binary_io.hpp"
#include "common/error.hpp"
#include "sim/bed_cache.hpp"
#include "sim/snapshot_build.hpp"
#include "sim/soil_generation.hpp"
#include "sim/time_scale.hpp"
#include "sim/world_state_io.hpp"

namespace rootdem {

namespace {

double wall_seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Heights of the bed's top surface and of a layer interface, from columns across the box: each
// column's highest element top (or the highest top of the lower layer), then the median over
// columns, so a few stray grains do not move the surface.
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

Simulation::Simulation(const SceneDef& scene)
    : scene_(scene),
      world_(std::make_unique<World>(scene)),
      root_(std::make_unique<RootModel>(scene)),
      sleep_(std::make_unique<SleepManager>(scene.sleep)),
      guard_(scene.numerics) {
  if (scene_.root.enabled) {
    world_->set_hook(root_.get());
    guard_.watch_root(root_.get());
  }
}

void Simulation::prepare_bed(const std::filesystem::path& cache_dir, SimulationObserver& observer) {
  if (!scene_.bed.from_lammps_data.empty()) {
    import_bed(observer);  // no cache: the file is the bed
    phase_ = Phase::Growth;
    return;
  }
  if (!cache_dir.empty()) {
    bed_.path = bed_path(cache_dir, scene_);
    if (std::filesystem::exists(bed_.path)) {
      try {
        BinaryReader in(bed_.path, kBedMagic, kBedVersion);
        read_world_state(*world_, in);
        if (scene_.root.enabled) root_->read_state(in, *world_);
        bed_.surface_y_m = in.get<double>();
        if (in.get<std::uint8_t>()) bed_.interface_y_m = in.get<double>();
        bed_.steps = in.get<std::uint64_t>();
        bed_.from_cache = true;
        phase_ = Phase::Growth;
        return;
      } catch (const InputError&) {
        // A corrupt or outdated cache entry is rebuilt below and overwritten.
        world_ = std::make_unique<World>(scene_);
        root_ = std::make_unique<RootModel>(scene_);
        if (scene_.root.enabled) {
          world_->set_hook(root_.get());
          guard_.watch_root(root_.get());
        }
      }
    }
  }
  const std::vector<Disk> obstacles = scene_.root.enabled ? RootModel::initial_disks(scene_) : std::vector<Disk>{};
  place_soil(*world_, scene_, obstacles);
  if (scene_.root.enabled) root_->create_initial_chain(*world_);
  consolidate(observer);
  finish_bed();
  if (!bed_.path.empty()) {
    BinaryWriter out;
    write_world_state(*world_, out);
    if (scene_.root.enabled) root_->write_state(out);
    out.put(bed_.surface_y_m);
    out.put<std::uint8_t>(bed_.interface_y_m.has_value());
    if (bed_.interface_y_m) out.put(*bed_.interface_y_m);
    out.put(bed_.steps);
    out.save(bed_.path, kBedMagic, kBedVersion);
  }
  phase_ = Phase::Growth;
}

void Simulation::consolidate(SimulationObserver& observer) {
  const auto t0 = std::chrono::steady_clock::now();
  last_progress_ = t0;
  bed_.steps = settle(observer, scene_.consolidation.duration_s, "consolidation");
  consolidation_wall_s_ = wall_seconds_since(t0);
  bed_.wall_time_s = consolidation_wall_s_;
}

std::uint64_t Simulation::settle(SimulationObserver& observer, double duration_s, const char* phase) {
  const double dt = world_->dt_s();
  const auto steps = static_cast<std::uint64_t>(std::llround(duration_s / dt));
  guard_.begin_phase(*world_, phase);
  for (std::uint64_t k = 0; k < steps; ++k) {
    world_->step();
    guard_.check(*world_);
    consolidation_particle_steps_ += double(world_->particles().size());
    report_progress(observer, double(k + 1) * dt, double(steps) * dt, false);
  }
  guard_.check_now(*world_);
  return steps;
}

void Simulation::finish_bed() {
  // The paper shortens the 530 mm generation box to the 250 mm soil box once the bed has settled.
  const auto& s = world_->particles().state;
  const auto& p = world_->particles().props;
  const double height = scene_.box.height_m;
  double top = 0;
  for (std::uint32_t i = 0; i < world_->soil_count(); ++i) top = std::max(top, s.y[i] + p.radius_m[i]);
  if (top > height)
    throw InputError(scene_.source.string() + ": the consolidated bed reaches " + std::to_string(top * 1e3) +
                     " mm, above [box] height_mm = " + std::to_string(height * 1e3) +
                     "; lower [soil] count or raise height_mm");
  world_->box().height_m = height;
  world_->box().lid = scene_.box.lid;
  world_->request_rebuild();

  const double column = 4 * *std::max_element(scene_.soil.radii_m.begin(), scene_.soil.radii_m.end());
  const auto ncol = static_cast<std::size_t>(std::max(1.0, std::floor(scene_.box.width_m / column)));
  std::vector<double> col_top(ncol, 0.0), lower_top(ncol, 0.0), upper_bottom(ncol, height);
  for (std::uint32_t i = 0; i < world_->soil_count(); ++i) {
    const auto c = std::min(ncol - 1, static_cast<std::size_t>(std::max(0.0, s.x[i] / column)));
    col_top[c] = std::max(col_top[c], s.y[i] + p.radius_m[i]);
    if (p.material[i] >= 1) lower_top[c] = std::max(lower_top[c], s.y[i] + p.radius_m[i]);
    if (p.material[i] == 0) upper_bottom[c] = std::min(upper_bottom[c], s.y[i] - p.radius_m[i]);
  }
  bed_.surface_y_m = median(col_top);
  if (scene_.soil.layers.size() > 1) {
    std::vector<double> mid(ncol);
    for (std::size_t c = 0; c < ncol; ++c) mid[c] = 0.5 * (lower_top[c] + upper_bottom[c]);
    bed_.interface_y_m = median(mid);
  }
}

std::unique_ptr<World> Simulation::release_world() {
  world_->set_hook(nullptr);
  return std::move(world_);
}

void Simulation::step_bed(std::uint64_t steps) {
  guard_.begin_phase(*world_, "settled bed");
  for (std::uint64_t k = 0; k < steps; ++k) {
    world_->step();
    guard_.check(*world_);
  }
}

void Simulation::grow(SimulationObserver& observer) {
  if (phase_ == Phase::Consolidation) throw std::logic_error("grow() before prepare_bed()");
  if (phase_ == Phase::Done) return;
  // Growth may run at a finer step than the consolidation (numerics.growth_dt_s).
  world_->set_dt(scene_.numerics.growth_step_s());
  world_->set_soil_step_multiple(scene_.numerics.growth_soil_step_multiple);
  // A control variant of the validation report: the settled bed loses its weight (set again on a
  // resume, before any energy is taken, since gravity is not part of a checkpoint).
  if (!scene_.controls.gravity_after_consolidation) world_->set_gravity(0.0, 0.0);
  const double dt = world_->dt_s();
  const auto total = static_cast<std::uint64_t>(std::llround(scene_.growth.duration_s / dt));
  if (sample_steps_.empty()) {
    // First entry (not a resume): start the clock and plan the sampling steps.
    if (scene_.root.enabled) root_->start_growth(*world_);
    growth_start_step_ = world_->steps();
    growth_start_s_ = world_->time_s();
    const double every = scene_.output.timeseries_every_s;
    for (std::uint64_t k = 0; double(k) * every <= scene_.growth.duration_s + 1e-12; ++k)
      sample_steps_.push_back(std::min<std::uint64_t>(total, std::llround(double(k) * every / dt)));
    for (double t : scene_.output.times_s) output_steps_.push_back(std::min<std::uint64_t>(total, std::llround(t / dt)));
    sample_steps_.insert(sample_steps_.end(), output_steps_.begin(), output_steps_.end());
    sample_steps_.push_back(total);
    std::sort(sample_steps_.begin(), sample_steps_.end());
    sample_steps_.erase(std::unique(sample_steps_.begin(), sample_steps_.end()), sample_steps_.end());
    output_steps_.erase(std::unique(output_steps_.begin(), output_steps_.end()), output_steps_.end());
    // The guard's tolerance is a fraction of the growth work, at least one element's pre-compression.
    const auto& r = scene_.root;
    const double floor = 0.5 * r.virtual_spring_kn_N_m * std::pow(r.spring_natural_length_m - r.precompressed_length_m, 2);
    guard_.begin_phase(*world_, "growth", scene_.root.enabled ? floor : 0.0);
    supplied_seen_J_ = root_->supplied_energy_J();
    gross_seen_J_ = root_->ledger().gross_supplied_J;
    strip_tops_at_start_ = strip_column_tops();
    next_checkpoint_s_ = scene_.output.checkpoint_every_s;
  }
  const auto t0 = std::chrono::steady_clock::now();
  last_progress_ = t0;
  const double wall_before = growth_wall_s_;
  auto handle_outputs = [&](std::uint64_t g) {
    if (next_sample_ < sample_steps_.size() && sample_steps_[next_sample_] == g) {
      rows_.push_back(sample());
      ++next_sample_;
    }
    if (next_output_ < output_steps_.size() && output_steps_[next_output_] == g) {
      observer.on_output(snapshot(), next_output_);
      ++next_output_;
    }
  };
  for (std::uint64_t g = world_->steps() - growth_start_step_; g < total; g = world_->steps() - growth_start_step_) {
    handle_outputs(g);
    if (double(g) * dt >= next_checkpoint_s_ && world_->at_soil_step_boundary()) {
      growth_wall_s_ = wall_before + wall_seconds_since(t0);
      observer.on_checkpoint();
      next_checkpoint_s_ += scene_.output.checkpoint_every_s;
    }
    world_->step();
    if (scene_.sleep.enabled && scene_.root.enabled) sleep_->update(*world_, *root_);
    const double supplied = root_->supplied_energy_J(), gross = root_->ledger().gross_supplied_J;
    guard_.add_supplied_energy(supplied - supplied_seen_J_, gross - gross_seen_J_);
    supplied_seen_J_ = supplied;
    gross_seen_J_ = gross;
    guard_.check(*world_);
    awake_integral_ += double(world_->active_count());
    report_progress(observer, double(g + 1) * dt, double(total) * dt, false);
  }
  handle_outputs(total);
  guard_.check_now(*world_);
  growth_wall_s_ = wall_before + wall_seconds_since(t0);
  phase_ = Phase::Done;
  report_progress(observer, double(total) * dt, double(total) * dt, true);
}

TimeseriesRow Simulation::sample() {
  TimeseriesRow row;
  row.t_sim_s = growth_time_s();
  row.t_exp_h = experiment_hours(scene_.time_scale, row.t_sim_s);
  if (scene_.root.enabled) {
    const auto tip = root_->tip(*world_);
    row.root_length_mm = root_->length_m(*world_) * 1e3;
    row.tip_x_mm = tip.x_m * 1e3;
    row.tip_depth_mm = (bed_.surface_y_m - tip.y_m) * 1e3;
    row.cap_reaction_N = root_->take_mean_cap_reaction();
    row.elements = static_cast<std::uint32_t>(root_->chain().size());
    row.stiffenings = root_->stiffenings();
    row.element_time_s = root_->take_mean_element_time();
    row.growth_work_J = root_->ledger().gross_supplied_J;
  }
  const std::vector<double> tops = strip_column_tops();
  double rise = 0;
  std::size_t n = 0;
  for (std::size_t c = 0; c < tops.size() && c < strip_tops_at_start_.size(); ++c)
    if (tops[c] > 0 && strip_tops_at_start_[c] > 0) {
      rise += tops[c] - strip_tops_at_start_[c];
      ++n;
    }
  row.surface_heave_mm = n ? rise / double(n) * 1e3 : 0.0;
  return row;
}

std::vector<double> Simulation::strip_column_tops() const {
  // Columns of four largest radii (as the bed's surface), over the strip centred on N0's x.
  const auto& s = world_->particles().state;
  const auto& p = world_->particles().props;
  const double column = 4 * *std::max_element(scene_.soil.radii_m.begin(), scene_.soil.radii_m.end());
  const double x0 = scene_.root.n0_x_m - kHeaveHalfWidth_m;
  const auto ncol = static_cast<std::size_t>(std::max(1.0, std::round(2 * kHeaveHalfWidth_m / column)));
  std::vector<double> tops(ncol, 0.0);
  for (std::uint32_t i = 0; i < world_->soil_count(); ++i) {
    const double c = (s.x[i] - x0) / column;
    if (!(c >= 0 && c < double(ncol))) continue;  // also a NaN position (fuzzing found one)
    auto& t = tops[static_cast<std::size_t>(c)];
    t = std::max(t, s.y[i] + p.radius_m[i]);
  }
  return tops;
}

double Simulation::growth_time_s() const {
  return phase_ == Phase::Consolidation ? 0.0 : double(world_->steps() - growth_start_step_) * world_->dt_s();
}

std::uint64_t Simulation::growth_steps() const {
  return phase_ == Phase::Consolidation ? 0 : world_->steps() - growth_start_step_;
}

double Simulation::mean_awake_fraction() const {
  const double steps = double(growth_steps());
  return steps > 0 ? awake_integral_ / steps / double(world_->particles().size()) : 1.0;
}

double Simulation::particle_steps_per_s() const {
  const double wall = consolidation_wall_s_ + growth_wall_s_;
  return wall > 0 ? (consolidation_particle_steps_ + awake_integral_) / wall : 0.0;
}

void Simulation::report_progress(SimulationObserver& observer, double t, double t_end, bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_progress_).count();
  if (!force && since < 1.0) return;
  const double steps_per_s =
      since > 0 && world_->steps() > progress_steps_ ? double(world_->steps() - progress_steps_) / since : 0.0;
  const double sim_rate = since > 0 && t > progress_t_ ? (t - progress_t_) / since : 0.0;
  progress_steps_ = world_->steps();
  progress_t_ = t;
  last_progress_ = now;
  observer.on_progress({phase_, t, t_end, steps_per_s, sim_rate > 0 ? (t_end - t) / sim_rate : 0.0, world_->active_count()});
}

Snapshot Simulation::snapshot() const {
  const double t = growth_time_s();
  return make_snapshot(*world_, scene_.root.enabled ? root_.get() : nullptr,
                       {t, experiment_hours(scene_.time_scale, t), bed_.surface_y_m, bed_.interface_y_m});
}

void Simulation::save_checkpoint(const std::filesystem::path& path) const {
  BinaryWriter out;
  out.put_string(bed_key(scene_));
  out.put<std::uint8_t>(static_cast<std::uint8_t>(phase_));
  write_world_state(*world_, out);
  root_->write_state(out);
  sleep_->write_state(out);
  out.put(guard_.reference_energy_J());
  out.put(guard_.supplied_energy_J());
  out.put(guard_.growth_work_J());
  out.put(guard_.growth_floor_J());
  out.put(guard_.worst_excess_fraction());
  out.put(bed_.surface_y_m);
  out.put<std::uint8_t>(bed_.interface_y_m.has_value());
  out.put(bed_.interface_y_m.value_or(0.0));
  out.put<std::uint8_t>(bed_.from_cache);
  out.put(bed_.steps);
  out.put(growth_start_step_);
  out.put(growth_start_s_);
  out.put_vector(sample_steps_);
  out.put_vector(output_steps_);
  out.put<std::uint64_t>(next_sample_);
  out.put<std::uint64_t>(next_output_);
  out.put_vector(rows_);
  out.put(supplied_seen_J_);
  out.put(gross_seen_J_);
  out.put_vector(strip_tops_at_start_);
  out.put(growth_wall_s_);
  out.put(consolidation_wall_s_);
  out.put(awake_integral_);
  out.put(consolidation_particle_steps_);
  out.put(next_checkpoint_s_);
  out.save(path, kCheckpointMagic, kCheckpointVersion);
}

void Simulation::load_checkpoint(const std::filesystem::path& path) {
  BinaryReader in(path, kCheckpointMagic, kCheckpointVersion);
  if (in.get_string() != bed_key(scene_)) in.fail("checkpoint belongs to a different scene");
  phase_ = static_cast<Phase>(in.get<std::uint8_t>());
  if (phase_ != Phase::Growth && phase_ != Phase::Done) in.fail("checkpoint phase out of range");
  read_world_state(*world_, in);
  root_->read_state(in, *world_);
  sleep_->read_state(in);
  const double ref = in.get<double>();
  const double supplied = in.get<double>();
  const double work = in.get<double>();
  const double floor = in.get<double>();
  const double worst = in.get<double>();
  guard_.restore(ref, supplied, work, floor, worst, world_->steps());
  bed_.surface_y_m = in.get<double>();
  const bool has_interface = in.get<std::uint8_t>() != 0;
  const double interface = in.get<double>();
  if (has_interface) bed_.interface_y_m = interface;
  bed_.from_cache = in.get<std::uint8_t>() != 0;
  bed_.steps = in.get<std::uint64_t>();
  growth_start_step_ = in.get<std::uint64_t>();
  growth_start_s_ = in.get<double>();
  sample_steps_ = in.get_vector<std::uint64_t>();
  output_steps_ = in.get_vector<std::uint64_t>();
  next_sample_ = in.get<std::uint64_t>();
  next_output_ = in.get<std::uint64_t>();
  rows_ = in.get_vector<TimeseriesRow>();
  supplied_seen_J_ = in.get<double>();
  gross_seen_J_ = in.get<double>();
  strip_tops_at_start_ = in.get_vector<double>();
  growth_wall_s_ = in.get<double>();
  consolidation_wall_s_ = in.get<double>();
  awake_integral_ = in.get<double>();
  consolidation_particle_steps_ = in.get<double>();
  next_checkpoint_s_ = in.get<double>();
  if (next_sample_ > sample_steps_.size() || next_output_ > output_steps_.size()) in.fail("checkpoint counters out of range");
}

}  // namespace rootdem
