#pragma once
// The comparison figure users put in papers: a simulated root (its final photo-like frame through
// the photo pipeline) beside a photographed one, each with its skeleton overlay, D ± 95 % CI and
// length, drawn on one canvas by matplotlib (plot/compare_side_by_side.py). The photograph's panel
// is its primary root, as in the paper, which compares the model root with a primary root.
// `rootdem compare` makes it alone; the report makes it for the first photograph given.
#include <filesystem>
#include "common/json.hpp"
#include <string>

#include "workflow/root_measure.hpp"

namespace rootdem::workflow {

// Writes OUT/<stem>.png (the figure), OUT/<stem>.json (its numbers) and the two cropped overlays
// OUT/<stem>_simulation.png and OUT/<stem>_photo.png; returns the JSON. A trace <photo stem>.rsml
// beside the photo is compared too.
nlohmann::json write_side_by_side(const std::filesystem::path& run_dir, const std::filesystem::path& photo,
                                  const std::filesystem::path& out_dir, const std::string& stem, RendererPool& pool);

// A measurement as the report shows it: D, CI, R², length (px, mm when scaled), status.
nlohmann::json measurement_summary(const analysis::Measurement& m);

// The overlay cropped to the skeleton (plus a margin) and shrunk to at most `max_side_px`.
cv::Mat cropped_overlay(const analysis::Analysis& a, int max_side_px = 1400);

// The photograph's primary root as the figure shows it: its D (box-counted on the root's path
// alone), CI, length, tortuosity and tip angle.
nlohmann::json primary_root_summary(const analysis::Analysis& a);

// The image with the primary root red and the rest of the skeleton grey, cropped to the root.
cv::Mat primary_root_overlay(const analysis::Analysis& a, int max_side_px = 1400);

}  // namespace rootdem::workflow
