#include "workflow/rerender_run.hpp"

#include <filesystem>
#include <map>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "render/frame_files.hpp"
#include "render/frame_renderer.hpp"
#include "render/movie_writer.hpp"
#include "sim/snapshot_io.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

struct Settings {
  render::RenderOptions render;
  render::FrameViews views = render::FrameViews::Both;
  render::ForceViewOptions forces;
  bool force_view() const { return views == render::FrameViews::Forces; }
};

Settings settings_of(const RerenderOptions& a) {
  Settings s;
  s.render.scale_px_per_mm = a.scale_px_per_mm;
  s.render.margin_mm = a.margin_mm;
  s.render.frame = a.frame;
  s.render.scale_bar = a.scale_bar;
  render::validate(s.render);
  s.views = render::parse_frame_views(a.view);
  s.forces.max_width_mm = a.force_width_mm;
  s.forces.colour_map = render::parse_colour_map(a.colour_map);
  if (a.force_scale_N) s.forces.force_scale_N = *a.force_scale_N;
  render::validate(s.forces);
  if (a.movie && !(a.fps >= render::kMinMovieFps && a.fps <= render::kMaxMovieFps))
    throw InputError("--fps " + std::to_string(a.fps) + ", allowed " + std::to_string(render::kMinMovieFps) + "-" +
                     std::to_string(render::kMaxMovieFps));
  return s;
}

// One snapshot checked as it will be drawn; its normal forces are appended when the force scale
// is the run's own.
void check_snapshot(const fs::path& p, const Settings& s, bool collect_forces, std::map<std::string, fs::path>& stems,
                    std::vector<float>& normal_forces_N) {
  const Snapshot snap = load_snapshot(p);
  render::image_geometry(snap, s.render);
  if (s.force_view()) {
    if (!snap.has_mechanics())
      throw InputError("snapshot format version " + std::to_string(snap.format_version) +
                       " has no contact forces, allowed version 2 or later for --view forces (re-run simulate)");
    std::vector<render::SegmentInstance> check;
    render::build_force_segments(snap, render::image_geometry(snap, s.render), s.forces, check);
    if (collect_forces)
      for (const auto& c : snap.contacts) normal_forces_N.push_back(c.normal_N);
  }
  const auto [it, fresh] = stems.emplace(render::frame_stem(snap), p);
  if (!fresh)
    throw InputError("same frame name " + it->first + " as " + it->second.filename().string() +
                     ", allowed snapshots at distinct times");
}

// Every snapshot is checked before the first frame is written, so a bad snapshot or scale leaves
// the output folder untouched. Snapshots are read again one at a time for drawing, which keeps
// memory flat however many a run saved.
void check_snapshots(const std::vector<fs::path>& paths, const RerenderOptions& a, Settings& s) {
  std::map<std::string, fs::path> stems;
  std::vector<float> normal_forces_N;  // of every snapshot, for a force scale shared by all frames
  for (const auto& p : paths) {
    try {
      check_snapshot(p, s, !a.force_scale_N, stems, normal_forces_N);
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.find(p.string()) != std::string::npos) throw;  // load_snapshot already names the file
      throw InputError(p.string() + ": " + what);
    }
  }
  if (s.force_view() && !a.force_scale_N) s.forces.force_scale_N = render::force_scale_for(std::move(normal_forces_N));
}

struct Drawn {
  nlohmann::json frames = nlohmann::json::array();
  std::vector<fs::path> movie_frames;
  double render_ms = 0, encode_ms = 0, write_ms = 0;
  Snapshot last;
};

Drawn draw_frames(const std::vector<fs::path>& paths, render::FrameRenderer& renderer, const fs::path& out_dir,
                  const Settings& s, const FrameWritten& on_frame) {
  Drawn d;
  render::FrameWriter writer(renderer, out_dir, s.views, s.forces);
  for (const auto& p : paths) {
    Snapshot snap = load_snapshot(p);
    const render::FrameFiles f = writer.write(snap);
    d.render_ms += f.render_ms;
    d.encode_ms += f.encode_ms;
    d.write_ms += f.write_ms;
    nlohmann::json entry = {{"t_sim_s", snap.t_sim_s}, {"t_exp_h", snap.t_exp_h},   {"render_ms", f.render_ms},
                            {"encode_ms", f.encode_ms}, {"write_ms", f.write_ms}};
    if (f.photo_png) entry["photo"] = f.photo_png->filename().string();
    if (f.mask_png) entry["mask"] = f.mask_png->filename().string();
    if (f.forces_png) entry["forces"] = f.forces_png->filename().string();
    d.frames.push_back(entry);
    d.movie_frames.push_back(f.forces_png ? *f.forces_png : f.photo_png ? *f.photo_png : *f.mask_png);
    if (on_frame) on_frame(render::frame_stem(snap), f.render_ms, f.encode_ms);
    if (&p == &paths.back()) d.last = std::move(snap);
  }
  return d;
}

}  // namespace

nlohmann::json rerender_run(const RerenderOptions& a, const FrameWritten& on_frame) {
  Settings s = settings_of(a);
  const fs::path run_dir = a.run_dir;
  const auto paths = list_snapshots(run_dir);
  if (paths.empty()) throw InputError((run_dir / "snapshots").string() + ": no .snap files to render");
  check_snapshots(paths, a, s);

  render::FrameRenderer renderer(s.render);
  const fs::path out_dir = a.out_dir;
  fs::create_directories(out_dir);
  const Drawn d = draw_frames(paths, renderer, out_dir, s, on_frame);
  const double n = static_cast<double>(paths.size());
  const auto geometry = renderer.geometry(d.last);
  nlohmann::json summary = {{"run_dir", fs::absolute(run_dir).lexically_normal().string()},
                            {"gl", renderer.gl_description()},
                            {"scale_px_per_mm", a.scale_px_per_mm},
                            {"width_px", geometry.width_px},
                            {"height_px", geometry.height_px},
                            {"view", a.view},
                            {"render_ms_per_frame", d.render_ms / n},
                            {"png_encode_ms_per_frame", d.encode_ms / n},
                            {"write_ms_per_frame", d.write_ms / n},
                            {"frames", d.frames}};
  if (s.force_view())
    summary["forces"] = {{"force_scale_N", s.forces.force_scale_N},
                         {"max_width_mm", s.forces.max_width_mm},
                         {"colour_map", a.colour_map},
                         {"scale_from", a.force_scale_N ? "--force-scale-N" : "99th percentile of the run's normal forces"}};
  if (a.movie) {
    const auto movie = render::write_movie(d.movie_frames, out_dir / "growth.mp4", a.fps);
    summary["movie"] = {{"file", movie.path.filename().string()}, {"codec", movie.codec}, {"fps", a.fps}};
  }
  write_file_atomic(out_dir / "render.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace rootdem::workflow
