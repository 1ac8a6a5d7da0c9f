#pragma once
// Tiles for thinning a mask piece by piece with OpenCV 4.6's ximgproc::thinning, whose cost is
// every pixel of its input on every pass: the tiles cover each component's pixels with rectangles
// whose halos (what a tile reads but does not write) are as small as exactness allows, so the
// library visits few pixels that are neither root nor halo.
#include <opencv2/core.hpp>
#include <vector>

namespace rootdem::analysis {

struct ThinningTile {
  int label = 0;     // the component (connectedComponentsWithStats label) the tile thins
  cv::Rect interior;  // pixels the tile writes: its component's pixels here, thinned
  cv::Rect context;   // pixels it reads: the interior with its halo, inside the component's box
};

// Plans tiles for components 1..n-1 of `labels` (`stats` as connectedComponentsWithStats gives
// them; `distance` the mask's distance to the background). Small components are one tile. A large
// one is cut on a 32 px grid; each grid cell's interior shrinks to the bounding box of the
// component's pixels in it, and cells of one column (or one row, whichever covers fewer pixels)
// merge while one rectangle with its halo costs no more than the two apart. A thinning pass moves
// information one pixel and the passes are bounded by the thickest radius nearby, so each grid
// cell's halo is twice the largest radius around the cell plus a margin (halo_px), and a merged
// rectangle takes the largest of its cells' halos: every written pixel is read with at least its
// own cell's halo around it. Interiors of one component never overlap.
std::vector<ThinningTile> plan_thinning_tiles(const cv::Mat& labels, const cv::Mat& stats, int n, const cv::Mat& distance);

// The halo of an interior: twice the largest radius found within 24 px of it, plus 6 px.
int halo_px(const cv::Mat& distance, const cv::Rect& interior);

// Thins every tile (in parallel) with ximgproc thinning of `type` and sets, in `out` (CV_8UC1, the
// labels' size, zeroed by the caller), the tile's interior pixels of its component that survive.
void thin_tiles(const cv::Mat& labels, const std::vector<ThinningTile>& tiles, int type, cv::Mat& out);

}  // namespace rootdem::analysis
