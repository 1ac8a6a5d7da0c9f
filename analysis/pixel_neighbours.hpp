#pragma once
// A pixel's 8-neighbourhood, as the skeleton's walkers and measures read it.
#include <array>
#include <opencv2/core/mat.hpp>

namespace rootdem::analysis {

// Neighbour offsets in cyclic order N, NE, E, SE, S, SW, W, NW: the crossing number walks them
// in turn.
inline constexpr std::array<int, 8> kRingDx{0, 1, 1, 1, 0, -1, -1, -1};
inline constexpr std::array<int, 8> kRingDy{-1, -1, 0, 1, 1, 1, 0, -1};

// Whether (x, y) lies inside the 8-bit `image` and is set; outside counts as background.
inline bool is_set(const cv::Mat& image, int x, int y) {
  return x >= 0 && y >= 0 && x < image.cols && y < image.rows && image.at<unsigned char>(y, x) != 0;
}

}  // namespace rootdem::analysis
