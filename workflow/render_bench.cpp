#include "workflow/render_bench.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <thread>
#include <vector>

#include "common/error.hpp"
#include "common/program_paths.hpp"
#include "render/force_view.hpp"
#include "render/frame_files.hpp"
#include "render/frame_renderer.hpp"
#include "render/png_file.hpp"
#include "render/synthetic_bed.hpp"
#include "sim/snapshot_io.hpp"
#include "workflow/elapsed.hpp"
#include "workflow/machine_info.hpp"
#include "workflow/sample_stats.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

// The bed drawn: the synthetic one grows its root frame by frame; a loaded snapshot is drawn as it is.
struct BenchBed {
  Snapshot full;
  std::string name;
  std::size_t soil = 0, root = 0;
  bool grows = false;
};

BenchBed bench_bed(const RenderBenchOptions& a) {
  BenchBed b;
  if (a.snapshot.empty()) {
    render::SyntheticBedDef def;
    def.root_elements = 200;
    b.full = render::synthetic_bed(def);
    b.name = "synthetic";
    b.grows = true;  // root disks come last, so a prefix of them is a shorter root
  } else {
    b.full = load_snapshot(a.snapshot);
    b.name = a.snapshot;
  }
  b.soil = static_cast<std::size_t>(std::count_if(b.full.disks.begin(), b.full.disks.end(),
                                                  [](const SnapshotDisk& d) { return d.kind == DiskKind::Soil; }));
  b.root = b.full.disks.size() - b.soil;
  return b;
}

// The bed with only the first `root_elements` root disks, as if the root had grown that far.
Snapshot with_root_prefix(const Snapshot& full, std::size_t soil, std::size_t root_elements) {
  Snapshot s = full;
  s.disks.resize(soil + std::min(root_elements, full.disks.size() - soil));
  s.root_chain.resize(s.disks.size() - soil);
  return s;
}

// One measure per series name (the JSON key it is summarised under), one value per measured frame.
using Series = std::map<std::string, std::vector<double>>;

class FrameLoop {
 public:
  FrameLoop(const RenderBenchOptions& a, const BenchBed& bed, render::FrameRenderer& renderer)
      : a_(a), bed_(bed), renderer_(renderer), forces_(!bed.full.contacts.empty()) {
    // A snapshot with contacts is also drawn as force chains (render/force_view.hpp), at its own scale.
    if (forces_) force_options_.force_scale_N = render::force_scale_for(std::vector<Snapshot>{bed.full});
  }

  void run() {
    const int total = a_.warmup_frames + a_.frames;
    for (int i = 0; i < total; ++i) {
      const std::size_t grown =
          bed_.grows ? 1 + static_cast<std::size_t>(i) * bed_.root / static_cast<std::size_t>(total) : bed_.root;
      const Snapshot snap = bed_.grows ? with_root_prefix(bed_.full, bed_.soil, grown) : bed_.full;
      draw(snap, i);
    }
    rss_end_mb_ = resident_mb();
  }

  bool forces() const { return forces_; }
  double force_scale_N() const { return force_options_.force_scale_N; }
  const Series& series() const { return series_; }
  nlohmann::json memory_json(double rss_start_mb) const {
    return {{"rss_start_mb", rss_start_mb},      {"rss_first_measured_mb", rss_after_warmup_mb_},
            {"rss_end_mb", rss_end_mb_},         {"rss_peak_mb", rss_peak_mb_},
            {"rss_growth_mb", rss_end_mb_ - rss_after_warmup_mb_}, {"rss_series_mb", rss_series_}};
  }

 private:
  void draw(const Snapshot& snap, int i) {
    const bool warming = i < a_.warmup_frames;
    const int measured = i - a_.warmup_frames;
    const double cpu0 = process_cpu_ms();
    renderer_.photo(snap, photo_);
    const double photo_cpu = process_cpu_ms() - cpu0;
    const render::FrameTiming pt = renderer_.last_timing();
    renderer_.mask(snap, mask_);
    const render::FrameTiming mt = renderer_.last_timing();
    if (forces_) draw_forces(snap, i == a_.warmup_frames, !warming);
    // Warm-up frames are encoded too, so the encoder's buffers are part of the memory baseline.
    if (warming || measured < a_.encode_frames) encode(snap, warming, measured == 0);
    if (warming) return;
    series_["photo_ms"].push_back(pt.total_ms());
    series_["photo_cpu_ms"].push_back(photo_cpu);
    series_["photo_draw_ms"].push_back(pt.draw_ms);
    series_["photo_readback_ms"].push_back(pt.readback_ms);
    series_["mask_ms"].push_back(mt.total_ms());
    series_["mask_draw_ms"].push_back(mt.draw_ms);
    series_["mask_readback_ms"].push_back(mt.readback_ms);
    const double rss = resident_mb();
    if (measured == 0) rss_after_warmup_mb_ = rss;
    if (measured % 25 == 0 || measured + 1 == a_.frames) rss_series_.push_back({measured, rss});
    rss_peak_mb_ = std::max(rss_peak_mb_, rss);
  }

  void draw_forces(const Snapshot& snap, bool first_measured, bool record) {
    const double cpu0 = process_cpu_ms();
    renderer_.forces(snap, force_options_, force_image_);
    const double cpu = process_cpu_ms() - cpu0;
    const render::FrameTiming ft = renderer_.last_timing();
    if (!a_.save_frames_dir.empty() && first_measured) {
      std::vector<std::uint8_t> png;
      render::encode_png(force_image_, png, render::PngContent::Image);
      render::write_png_file(fs::path(a_.save_frames_dir) / ("bench_" + render::frame_stem(snap) + "_forces.png"), png);
    }
    if (!record) return;
    series_["forces_ms"].push_back(ft.total_ms());
    series_["forces_cpu_ms"].push_back(cpu);
    series_["forces_draw_ms"].push_back(ft.draw_ms);
  }

  void encode(const Snapshot& snap, bool warming, bool save) {
    for (const bool is_photo : {true, false}) {
      const auto t0 = std::chrono::steady_clock::now();
      render::encode_png(is_photo ? photo_ : mask_, png_, is_photo ? render::PngContent::Image : render::PngContent::BinaryMask);
      const double ms = ms_since(t0);
      if (warming) continue;
      const std::string view = is_photo ? "photo" : "mask";
      series_[view + "_png_encode_ms"].push_back(ms);
      series_[view + "_png_mb"].push_back(static_cast<double>(png_.size()) / (1024.0 * 1024.0));
      if (!a_.save_frames_dir.empty() && save)
        render::write_png_file(fs::path(a_.save_frames_dir) / ("bench_" + render::frame_stem(snap) + "_" + view + ".png"), png_);
    }
  }

  const RenderBenchOptions& a_;
  const BenchBed& bed_;
  render::FrameRenderer& renderer_;
  const bool forces_;
  render::ForceViewOptions force_options_;
  Series series_;
  cv::Mat photo_, mask_, force_image_;  // reused, as FrameWriter does
  std::vector<std::uint8_t> png_;
  nlohmann::json rss_series_ = nlohmann::json::array();  // [measured frame, MB]
  double rss_after_warmup_mb_ = 0, rss_peak_mb_ = 0, rss_end_mb_ = 0;
};

}  // namespace

void validate(const RenderBenchOptions& a) {
  if (a.frames < 1 || a.frames > 100000) throw InputError("--frames " + std::to_string(a.frames) + ", allowed 1-100000");
  if (a.warmup_frames < 0 || a.warmup_frames > 1000)
    throw InputError("--warmup-frames " + std::to_string(a.warmup_frames) + ", allowed 0-1000");
  if (a.encode_frames < 0 || a.encode_frames > 100000)
    throw InputError("--encode-frames " + std::to_string(a.encode_frames) + ", allowed 0-100000");
}

nlohmann::json run_render_bench(const RenderBenchOptions& a) {
  validate(a);
  render::RenderOptions options;
  options.scale_px_per_mm = a.scale_px_per_mm;
  options.force_quads = a.force_quads;
  const double rss_start_mb = resident_mb();
  render::FrameRenderer renderer(options);
  const BenchBed bed = bench_bed(a);
  const auto geometry = renderer.geometry(bed.full);
  FrameLoop loop(a, bed, renderer);
  loop.run();

  nlohmann::json j = {
      {"benchmark", "render"},
      {"version", rootdem_version()},
      {"git_commit", rootdem_git_commit()},
      {"gl", renderer.gl_description()},
      {"max_point_sprite_radius_px", renderer.max_point_sprite_radius_px()},
      {"force_quads", a.force_quads},
      {"hardware_threads", std::thread::hardware_concurrency()},
      {"llvmpipe_threads", a.llvmpipe_threads},
      {"bed", bed.name},
      {"soil_disks", bed.soil},
      {"root_disks", bed.root},
      {"scale_px_per_mm", a.scale_px_per_mm},
      {"width_px", geometry.width_px},
      {"height_px", geometry.height_px},
      {"frames", a.frames},
      {"warmup_frames", a.warmup_frames},
      {"contacts", bed.full.contacts.size()},
      {"png_compression_level", render::kPngCompressionLevel},
  };
  // The PNG series are listed even when no frame was encoded (all zero).
  for (const char* always : {"photo_png_encode_ms", "mask_png_encode_ms", "photo_png_mb", "mask_png_mb"})
    j[always] = to_json(SampleSummary{});
  for (const auto& [name, values] : loop.series()) j[name] = to_json(summarise(values));
  j.update(loop.memory_json(rss_start_mb));
  if (loop.forces()) j["force_scale_N"] = loop.force_scale_N();
  return j;
}

}  // namespace rootdem::workflow
