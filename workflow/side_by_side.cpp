#include "workflow/side_by_side.hpp"

#include <algorithm>
#include <fstream>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "analysis/image_io.hpp"
#include "analysis/overlay.hpp"
#include "analysis/rsml_trace.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/plot_runner.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;
namespace an = rootdem::analysis;

namespace {

// `r` grown by a margin of a tenth of its longer side (at least 20 px) and widened to at least a
// fifth of the image's shorter side, so a straight root is not cropped to a sliver.
cv::Rect with_margin(cv::Rect r, cv::Size image) {
  const int pad = std::max(20, std::max(r.width, r.height) / 10);
  const int min_w = std::min(image.width, image.height) / 5;
  r.x -= pad + std::max(0, (min_w - r.width) / 2);
  r.width += 2 * pad + std::max(0, min_w - r.width);
  r.y -= pad;
  r.height += 2 * pad;
  return r;
}

// D with its interval and fit, the skeleton length in px and (with a scale) mm; null where unmeasured.
template <class Box>
void add_dimension_and_length(nlohmann::json& j, const Box& box, double length_px, const std::optional<double>& px_per_mm) {
  const bool d = box.has_estimate;
  j["fractal_dimension"] = d ? nlohmann::json(box.fractal_dimension) : nlohmann::json(nullptr);
  j["fractal_dimension_ci95"] = d ? nlohmann::json::array({box.ci95_low, box.ci95_high}) : nlohmann::json(nullptr);
  j["r_squared"] = d ? nlohmann::json(box.r_squared) : nlohmann::json(nullptr);
  j["length_px"] = length_px;
  j["length_mm"] = px_per_mm ? nlohmann::json(length_px / *px_per_mm) : nlohmann::json(nullptr);
  j["px_per_mm"] = px_per_mm ? nlohmann::json(*px_per_mm) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json measurement_summary(const an::Measurement& m) {
  nlohmann::json j;
  add_dimension_and_length(j, m.box, m.length_px, m.px_per_mm);
  j["status"] = m.status;
  j["input"] = an::to_string(m.input);
  return j;
}

cv::Mat cropped_overlay(const an::Analysis& a, int max_side_px) {
  const cv::Mat overlay = an::render_overlay(a);
  cv::Rect box(0, 0, overlay.cols, overlay.rows);
  const cv::Mat& found = a.images.skeleton.empty() ? a.images.mask : a.images.skeleton;
  if (!found.empty() && cv::countNonZero(found) > 0) {
    cv::Rect r = cv::boundingRect(found);
    r.x += a.images.origin.x;
    r.y += a.images.origin.y;
    box = with_margin(r, overlay.size()) & box;
  }
  cv::Mat crop = overlay(box).clone();
  const double shrink = double(max_side_px) / std::max(crop.cols, crop.rows);
  if (shrink < 1.0) cv::resize(crop, crop, cv::Size(), shrink, shrink, cv::INTER_AREA);
  return crop;
}

nlohmann::json primary_root_summary(const an::Analysis& a) {
  nlohmann::json j;
  const an::Measurement& m = a.measurement;
  if (!m.traits || !m.traits->primary.found) {
    j["fractal_dimension"] = nullptr;
    j["fractal_dimension_ci95"] = nullptr;
    j["r_squared"] = nullptr;
    j["length_px"] = 0.0;
    j["length_mm"] = nullptr;
    j["status"] = "unreliable: no primary root found";
    return j;
  }
  const an::PrimaryRoot& p = m.traits->primary;
  add_dimension_and_length(j, p.box, p.length_px, m.px_per_mm);
  j["tortuosity"] = p.tortuosity;
  j["tip_angle_deg"] = p.tip_angle_deg;
  j["status"] = p.box.status;
  j["input"] = an::to_string(m.input);
  return j;
}

cv::Mat primary_root_overlay(const an::Analysis& a, int max_side_px) {
  cv::Mat bgr = an::dimmed_bgr(a.images.image, 0.6);
  if (a.architecture.roots.empty()) return cropped_overlay(a, max_side_px);
  const cv::Point o = a.images.origin;
  const int stroke = std::max(1, std::max(bgr.cols, bgr.rows) / 800);
  if (!a.images.skeleton.empty()) bgr(cv::Rect(o, a.images.skeleton.size())).setTo(cv::Scalar(150, 150, 150), a.images.skeleton);
  const auto& path = a.architecture.roots.front().pixels;
  for (std::size_t i = 1; i < path.size(); ++i) cv::line(bgr, path[i - 1] + o, path[i] + o, cv::Scalar(0, 0, 255), stroke);
  const cv::Rect r = with_margin(cv::boundingRect(path) + o, bgr.size());
  cv::Mat crop = bgr(r & cv::Rect(0, 0, bgr.cols, bgr.rows)).clone();
  const double shrink = double(max_side_px) / std::max(crop.cols, crop.rows);
  if (shrink < 1.0) cv::resize(crop, crop, cv::Size(), shrink, shrink, cv::INTER_AREA);
  return crop;
}

namespace {

// D of the trace's primary root: the longest root that is not a lateral, rasterised alone.
std::optional<double> traced_primary_dimension(const fs::path& rsml, cv::Size size) {
  const an::RsmlTrace all = an::read_rsml(rsml);
  an::RsmlTrace primary;
  double longest = -1;
  for (std::size_t i = 0; i < all.polylines.size(); ++i) {
    if (all.depths[i] != 0) continue;
    double length = 0;
    for (std::size_t k = 1; k < all.polylines[i].size(); ++k) length += cv::norm(all.polylines[i][k] - all.polylines[i][k - 1]);
    if (length > longest) {
      longest = length;
      primary.polylines = {all.polylines[i]};
    }
  }
  if (primary.polylines.empty()) return std::nullopt;
  const an::BoxDimension d = an::box_counting_dimension(an::rasterise_trace(primary, size));
  if (!d.has_estimate) return std::nullopt;
  return d.fractal_dimension;
}

}  // namespace

nlohmann::json write_side_by_side(const fs::path& run_dir, const fs::path& photo, const fs::path& out_dir,
                                  const std::string& stem, RendererPool& pool) {
  if (!fs::is_regular_file(photo)) throw InputError("PHOTO: '" + photo.string() + "' not found, allowed an image file");
  nlohmann::json summary;
  {
    std::ifstream in(run_dir / "summary.json");
    if (!in) throw InputError("RUN_DIR: '" + run_dir.string() + "' has no summary.json, allowed a finished `rootdem simulate` run");
    summary = nlohmann::json::parse(in, nullptr, false);
    if (summary.is_discarded())
      throw InputError("RUN_DIR: '" + (run_dir / "summary.json").string() + "' is not valid JSON, allowed a finished `rootdem simulate` run");
  }
  const Snapshot snap = final_snapshot(run_dir);
  // The run's photo-like frame, as saved in RUN/frames/, through the photo pipeline.
  const PipelineComparison sim = photo_and_mask(snap, run_imaging(run_dir), pool);
  std::optional<fs::path> trace;
  if (fs::path t = fs::path(photo).replace_extension(".rsml"); fs::is_regular_file(t)) trace = t;
  an::AnalysisOptions po;  // the photo's own resolution tag, if any
  const an::Analysis ph = an::analyze_image(photo, po, trace);

  fs::create_directories(out_dir);
  const fs::path sim_png = out_dir / (stem + "_simulation.png"), photo_png = out_dir / (stem + "_photo.png");
  an::write_png_atomic(sim_png, cropped_overlay(sim.photo));
  // The paper compares its model root with a primary root, so the photograph's panel is its primary
  // root (red; the rest of the skeleton grey), with that root's own D and length.
  an::write_png_atomic(photo_png, primary_root_overlay(ph));
  nlohmann::json j;
  j["simulation"] = measurement_summary(sim.photo.measurement);
  j["simulation"]["run_dir"] = fs::absolute(run_dir).string();
  j["simulation"]["scene"] = summary.value("scene", "");
  j["simulation"]["seed"] = summary.value("seed", 0);
  j["simulation"]["t_sim_s"] = snap.t_sim_s;
  j["simulation"]["t_exp_h"] = snap.t_exp_h;
  j["simulation"]["overlay_png"] = sim_png.filename().string();
  j["simulation"]["exact_mask"] = measurement_summary(sim.mask.measurement);
  j["photo"] = primary_root_summary(ph);
  j["photo"]["what"] = "primary root";
  j["photo"]["whole_root_system"] = measurement_summary(ph.measurement);
  j["photo"]["image"] = fs::absolute(photo).string();
  j["photo"]["overlay_png"] = photo_png.filename().string();
  if (ph.measurement.trace) {
    const auto& t = *ph.measurement.trace;
    const std::optional<double> primary_d = traced_primary_dimension(t.path, ph.measurement.image_size);
    j["photo"]["trace"] = {{"path", t.path.string()},
                           {"traced_length_px", t.traced_length_px},
                           {"fractal_dimension", primary_d ? nlohmann::json(*primary_d) : nlohmann::json(nullptr)},
                           {"what", "the trace's primary root"},
                           {"whole_system_fractal_dimension",
                            t.box.has_estimate ? nlohmann::json(t.box.fractal_dimension) : nlohmann::json(nullptr)}};
  }
  const fs::path json_path = out_dir / (stem + ".json");
  write_file_atomic(json_path, j.dump(2) + "\n");
  run_plot_script("compare_side_by_side.py", {json_path.string(), (out_dir / (stem + ".png")).string()});
  return j;
}

}  // namespace rootdem::workflow
