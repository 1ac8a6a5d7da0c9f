#pragma once
// Seeds (and the like: a root crown, a clump of debris) in a root mask: parts much thicker than
// the roots whose outline is a short convex oval, at the top of what they touch. Roots taper; a
// seed is a plump blob the roots leave downwards.
#include <opencv2/core.hpp>

namespace rootdem::analysis {

struct SeedOptions {
  // A part is thick when its inscribed radius exceeds this many typical root radii.
  double thickness_ratio = 2.5;
  double min_radius_px = 3.0;
  double max_aspect = 3.0;      // long / short axis of the fitted ellipse
  double min_solidity = 0.85;   // area / convex hull area
  // A seed stands out: of a ring 3-4 px outside it, at most this share lies on the mask (the
  // roots leaving it). A thick knot inside a dense root mass is surrounded by roots.
  double max_contact = 0.4;
  // And it is much plumper than what leaves it: the thickest part of the mask in that ring has at
  // most this share of the blob's inscribed radius (a root thickening towards its base has not).
  double max_neck_ratio = 0.5;
  // And a seed is where roots start: no part of the mask it touches reaches higher than this many
  // of its radii above its top (a knot where roots cross has roots above it).
  double max_rise_radii = 1.0;
};

// Median distance-map value on the mask's medial ridge (pixels not below any 8-neighbour): the
// typical root radius + 0.5 px. 0 for an empty mask.
double typical_root_radius(const cv::Mat& distance);

// Pixels of seed-like blobs in `mask` (grown by 2 px, their filled inside included). The line
// filter sees a seed's rim, not its inside: `mask` is the thresholded mask with its solid holes
// filled (fill_solid_holes, mask_holes.hpp), `distance` its distance map, `typical_radius_px` the
// roots' typical radius (typical_root_radius of the unfilled mask). `count` receives the number
// of blobs.
cv::Mat find_seeds(const cv::Mat& mask, const cv::Mat& distance, double typical_radius_px, const SeedOptions& options = {},
                   int* count = nullptr);

}  // namespace rootdem::analysis
