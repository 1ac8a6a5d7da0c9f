#include "workflow/report_measure.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/measurement_json.hpp"
#include "workflow/side_by_side.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;
namespace an = rootdem::analysis;
using nlohmann::json;

namespace {

std::optional<double> dimension_of(const an::Analysis& a) {
  return a.measurement.box.has_estimate ? std::optional<double>(a.measurement.box.fractal_dimension) : std::nullopt;
}

std::optional<double> layer_dimension_of(const an::Analysis& a, double scale_px_per_mm) {
  if (a.measurement.length_px < kMinLayerPartLength_mm * scale_px_per_mm) return std::nullopt;
  return dimension_of(a);
}

std::optional<double> number(const json& j, const char* key) {
  if (j.contains(key) && j[key].is_number()) return j[key].get<double>();
  return std::nullopt;
}

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

}  // namespace

std::optional<double> tip_depth_at(const std::vector<TimeseriesSample>& rows, double t) {
  if (rows.empty() || rows.back().t_sim_s < t - 1e-9) return std::nullopt;
  const auto it = std::min_element(rows.begin(), rows.end(), [t](const auto& a, const auto& b) {
    return std::abs(a.t_sim_s - t) < std::abs(b.t_sim_s - t);
  });
  return it->tip_depth_mm;
}

void attach_uniform_reference(RootCase& layered, const RootCase& uniform, const std::vector<FigureRun>& uniform_runs,
                              std::size_t prescribed) {
  layered.reference_run = uniform.requested;
  double sum = 0;
  std::size_t n = 0;
  for (const auto& r : layered.runs)
    if (r.finished && r.interface_depth_mm) {
      sum += *r.interface_depth_mm;
      ++n;
    }
  if (!n) return;
  const double depth = sum / double(n);
  for (const RootRun& u : uniform.runs) {
    if (!u.finished) continue;
    const auto fig = std::find_if(uniform_runs.begin(), uniform_runs.end(), [&](const FigureRun& f) { return f.seed == u.seed; });
    if (fig == uniform_runs.end()) continue;
    Snapshot s = fig->final_snapshot;
    s.interface_y_mm = s.surface_y_mm - depth;
    RootRun ref = u;
    ref.windows = layer_windows(s, prescribed);
    ref.interface_depth_mm = depth;
    layered.reference.push_back(ref);
  }
}

MeasuredRun measure_run(const EnsembleRun& r, const std::string& case_name, const fs::path& out, std::size_t prescribed,
                        double stall_window, double min_growth_mm, RendererPool& pool) {
  MeasuredRun m;
  m.checks.id = r.id;
  m.checks.seed = r.seed;
  m.checks.status = r.summary.value("status", "failed");
  m.checks.finished = r.ok;
  m.row = {{"id", r.id}, {"seed", r.seed}, {"dir", fs::relative(r.dir, out).string()}, {"reused", r.reused},
           {"status", m.checks.status}, {"message", r.summary.value("message", "")},
           {"wall_time_s", r.summary.value("wall_time_s", 0.0)}};
  if (!r.ok) return m;

  const Snapshot snap = final_snapshot(r.dir);
  const double scale = r.summary.value("analysis_scale_px_per_mm", 10.0);
  const RootDimensions dims = measure_root(snap, scale, pool);
  FigureRun fr{case_name, r.seed, r.dir, r.timeseries, out / "data" / (case_name + "_" + r.id + "_mask.json"), snap};
  an::write_measurement_json(fr.measurement_json, dims.whole.measurement);
  m.figure = fr;
  m.checks.d_root = dimension_of(dims.whole);
  m.checks.d_line = dimension_of(dims.line);
  if (dims.top) m.checks.d_top = layer_dimension_of(*dims.top, scale);
  if (dims.bottom) m.checks.d_bottom = layer_dimension_of(*dims.bottom, scale);
  m.checks.cap_slope_N_per_mm = number(r.summary, "cap_reaction_depth_slope_N_per_mm");
  m.checks.windows = layer_windows(snap, prescribed);
  if (snap.interface_y_mm) m.checks.interface_depth_mm = snap.surface_y_mm - *snap.interface_y_mm;

  m.advance.seed = r.seed;
  for (const auto& row : r.timeseries) m.advance.max_tip_depth_mm = std::max(m.advance.max_tip_depth_mm, row.tip_depth_mm);
  m.advance.first_stall_depth_mm = first_stall_depth_mm(r.timeseries, stall_window, min_growth_mm);
  m.advance.floor_depth_mm = snap.surface_y_mm;

  json& row = m.row;
  row["fractal_dimension"] = measurement_summary(dims.whole.measurement);
  row["straight_counterpart"] = measurement_summary(dims.line.measurement);
  row["dimension_minus_line"] =
      m.checks.d_root && m.checks.d_line ? json(*m.checks.d_root - *m.checks.d_line) : json(nullptr);
  if (dims.top) row["fractal_dimension_top"] = measurement_summary(dims.top->measurement);
  if (dims.bottom) row["fractal_dimension_bottom"] = measurement_summary(dims.bottom->measurement);
  if (snap.interface_y_mm) {
    const LayerWindows& w = m.checks.windows;
    row["layer_windows"] = w.measured ? json{{"window_mm", w.window_mm}, {"tortuosity_top", w.tortuosity_top},
                                             {"tortuosity_bottom", w.tortuosity_bottom}, {"log_ratio", w.log_ratio()},
                                             {"grown_above_mm", w.grown_above_mm}, {"grown_below_mm", w.grown_below_mm}}
                                      : json{{"why", w.why}, {"grown_above_mm", w.grown_above_mm},
                                             {"grown_below_mm", w.grown_below_mm}};
  }
  for (const char* k : {"root_length_mm", "tip_depth_mm", "tortuosity", "tortuosity_top", "tortuosity_bottom",
                        "cap_reaction_depth_slope_N_per_mm", "interface_depth_mm", "t_sim_s", "t_exp_h", "stiffenings"})
    if (r.summary.contains(k)) row[k] = r.summary[k];
  row["tip_depth_at_0.20s_mm"] = optional_json(tip_depth_at(r.timeseries, 0.20));
  row["max_tip_depth_mm"] = m.advance.max_tip_depth_mm;
  row["first_stall_depth_mm"] = optional_json(m.advance.first_stall_depth_mm);

  const PipelineComparison pc = photo_and_mask(snap, run_imaging(r.dir), pool);
  const auto dp = dimension_of(pc.photo), dm = dimension_of(pc.mask);
  m.pipeline_found_root = dp.has_value();
  if (dp && dm) m.pipeline_difference = *dp - *dm;
  row["photo_pipeline_vs_mask"] = {{"photo", measurement_summary(pc.photo.measurement)},
                                   {"mask", measurement_summary(pc.mask.measurement)},
                                   {"difference", optional_json(m.pipeline_difference)}};
  return m;
}

}  // namespace rootdem::workflow
