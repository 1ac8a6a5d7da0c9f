#pragma once
// Cut stems in a root mask: the shoot's base left on an excavated root crown (the DIRT protocol
// photographs crowns with the stem cut a few centimetres above them, pointing up). Its colour is
// often that of the roots (woody, tan or brown), so it is found by shape and position: a ribbon
// much thicker than the roots, of even width, running from the top of the crown's object to where
// the crown begins (the mask splits into roots, thins or swells into a mass).
#include <opencv2/core.hpp>

namespace rootdem::analysis {

struct StemOptions {
  // A stem is much thicker than the roots: its radius at least this many typical root radii (the
  // seed detector's rule for "much thicker").
  double thickness_ratio = 2.5;
  // It starts near the object's top: within this many times that thickness (thickness_ratio
  // typical radii) of the topmost pixel.
  double start_search_radii = 4.0;
  // And it is a ribbon, longer than a seed can be (seed_detector.hpp: at most three widths long):
  // at least this many of its radii from its first thick ring to the crown.
  double min_length_radii = 6.0;
  // Along the stem the cross-section's largest radius stays within these factors of the stem's
  // scale (its largest radius one diameter past its start), and the box around its thick pixels
  // stays no wider (diagonal) than this many radii, as one stem's does and a split into roots does
  // not: the crown begins where that stops for longer than one radius.
  double min_radius_factor = 0.6;
  double max_radius_factor = 1.6;
  double max_thick_extent_radii = 3.5;
};

// Pixels of cut stems in `mask` (CV_8UC1, roots != 0; as for seeds, with its solid holes filled:
// the line filter sees a stem wider than the widest root as its rim, and segmentation fills
// insides up to a large seed's area, so a longer hollow stem is not found). `distance` is that
// mask's distance map (segmentation passes the one of the mask before its seeds were taken out),
// `typical_radius_px` the roots' typical radius (typical_root_radius). Each object with a part as
// thick as a stem, not running along the image's border, is walked from its topmost pixel in
// rings of equal geodesic distance; the rings of the stem are those whose thickest part keeps the
// stem's radius. `count` receives the number of stems.
cv::Mat find_cut_stems(const cv::Mat& mask, const cv::Mat& distance, double typical_radius_px,
                       const StemOptions& options = {}, int* count = nullptr);

}  // namespace rootdem::analysis
