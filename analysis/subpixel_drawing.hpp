#pragma once
// OpenCV's drawing functions take vertices in fixed point (their `shift` argument): with 8
// fractional bits a sub-pixel vertex (of the exact fractals) is rounded to 1/256 px, not to a
// whole pixel.
#include <cmath>
#include <opencv2/core/types.hpp>

namespace rootdem::analysis {

inline constexpr int kSubpixelShift = 8;  // 1/256 px
inline constexpr double kSubpixelScale = 1 << kSubpixelShift;

// (x, y) in pixels as a fixed-point vertex for a drawing call given `kSubpixelShift`.
inline cv::Point subpixel_point(double x, double y) {
  return {static_cast<int>(std::lround(x * kSubpixelScale)), static_cast<int>(std::lround(y * kSubpixelScale))};
}

}  // namespace rootdem::analysis
