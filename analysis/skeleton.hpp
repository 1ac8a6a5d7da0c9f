#pragma once
// One-pixel skeletons with OpenCV contrib's ximgproc::thinning, and removal of spurs.
#include <opencv2/core.hpp>
#include <string>

namespace rootdem::analysis {

enum class ThinningMethod { zhang_suen, guo_hall };
const char* to_string(ThinningMethod m);

// Thins `mask` (any non-zero pixel) with OpenCV's thinning, giving the same pixels as thinning
// the whole image at a fraction of the cost (OpenCV 4.6 scans the whole image on every
// iteration):
// - each 8-connected component is thinned alone, in its bounding box padded by one pixel
//   (OpenCV's thinning never alters the outermost row and column, and a pixel's fate depends only
//   on its own component);
// - a large component is cut into tiles with a halo (thinning_tiles.hpp: each tile shrunk to its
//   root pixels, tiles of a column or row merged where that visits fewer pixels), and tiles run in
//   parallel: a thinning pass moves information one pixel, the passes needed are bounded by the
//   thickest radius, so a halo of twice that many pixels keeps each tile's interior exact.
// `distance` is the mask's distance transform when the caller has it (computed otherwise).
// Returns 0/255.
cv::Mat thin(const cv::Mat& mask, ThinningMethod method, const cv::Mat& distance = {});

// Removes tip branches (tip to nearest junction) shorter than the root's radius at the junction
// plus `extra_px`: the thinning leaves such spurs wherever the outline is rough. `distance` is the
// Euclidean distance transform of the mask the skeleton came from (radius + 0.5 px on the
// centre line). Repeats up to `passes` times, as removing a spur can expose another.
cv::Mat prune_spurs(const cv::Mat& skeleton, const cv::Mat& distance, double extra_px, int passes = 3);

// Deletes the corner pixel of every L-shaped step (a pixel whose two 4-neighbours also touch each
// other diagonally) when that keeps the skeleton's topology: OpenCV's thinning leaves such
// 4-connected staircases on slanted roots, and Kimura's link counts would count each of those
// diagonal steps as two orthogonal ones (+17 % on a 7 px root at 22.5 deg).
void remove_staircase_corners(cv::Mat& skeleton);

// The skeleton the measurements use: thin, remove staircase corners, prune spurs.
cv::Mat skeletonize(const cv::Mat& mask, ThinningMethod method, const cv::Mat& distance, double spur_extra_px);

// Crossing number of the pixel at (x, y): 0->1 transitions around its 8 neighbours (Rutovitz);
// 1 at a tip, 2 along a line, >= 3 at a junction, whatever the staircase pattern of the line.
int crossing_number(const cv::Mat& skeleton, int x, int y);

}  // namespace rootdem::analysis
