#pragma once
// The overlay PNG: the photo or mask with the skeleton (red), its tips (green), branch points
// (blue), the trace when given (yellow) and the region of interest (cyan).
#include <filesystem>
#include <opencv2/core.hpp>

#include "analysis/analyze.hpp"

namespace rootdem::analysis {

// The analysed image (grey or BGR) as BGR at `brightness` (0..1) of its own: the background every
// overlay draws on, dimmed so that the drawing stands out on bright roots and white masks alike.
cv::Mat dimmed_bgr(const cv::Mat& image, double brightness);

cv::Mat render_overlay(const Analysis& analysis);

// Renders and writes the overlay atomically.
void write_overlay(const std::filesystem::path& path, const Analysis& analysis);

// The debug overlay (`--debug`): what was kept (white, skeleton red) and every removed object
// coloured by the reason it was dropped (removal_reason.hpp), the region outside the substrate
// tinted, calibration discs circled, and a legend with the objects of each reason.
cv::Mat render_debug_overlay(const Analysis& analysis);
void write_debug_overlay(const std::filesystem::path& path, const Analysis& analysis);

}  // namespace rootdem::analysis
