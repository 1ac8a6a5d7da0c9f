#pragma once
// Centrelines of the synthetic root images (synthetic_photo.hpp, synthetic_scene.hpp): random walks
// that stop at a margin from the border, their length, and their anti-aliased drawing.
#include <opencv2/core.hpp>
#include <vector>

namespace rootdem::analysis::testing {

// From `start` at `angle_rad` (0 = +x, pi/2 = down the image), `steps` steps of `step_px`, the
// heading jittered by a normal of sigma `jitter_rad` per step; ends before leaving the image less
// `margin_px` on every side.
std::vector<cv::Point2d> wander(cv::Point2d start, double angle_rad, int steps, double step_px, double jitter_rad,
                                cv::RNG& rng, cv::Size size, double margin_px);

// Sum of the segment lengths.
double polyline_length_px(const std::vector<cv::Point2d>& line);

// A polyline drawn anti-aliased, w px wide (sub-pixel precision).
void draw_polyline(cv::Mat& image, const std::vector<cv::Point2d>& line, const cv::Scalar& colour, double width_px);

}  // namespace rootdem::analysis::testing
