#pragma once
// Options and result of separating roots from background in a photograph.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "analysis/disc_marker.hpp"
#include "analysis/removal_reason.hpp"

namespace rootdem::analysis {

// light: roots brighter than the background (white roots on dark soil or blue paper);
// dark: roots darker (a flatbed scan, roots on agar).
enum class Polarity { automatic, light, dark };
enum class ThresholdMethod { hysteresis, otsu, adaptive };
enum class ColourCue { automatic, on, off };

const char* to_string(Polarity p);
const char* to_string(ThresholdMethod t);

// The detectors of things that are not roots (removal_reason.hpp), each of which can be turned off.
struct NonRootOptions {
  bool frames = true;          // search the substrate only (coloured paper, agar within its frame)
  bool discs = true;           // calibration discs (disc_marker.hpp)
  bool labels = true;          // labels, rulers (label_detector.hpp)
  bool handwriting = true;     // rows of letter-sized marks
  bool shoots = true;          // green tissue (green_tissue.hpp)
  bool seeds = true;           // thick compact blobs (seed_detector.hpp)
  bool stems = true;           // cut stems on root crowns (stem_detector.hpp)
  bool straight_edges = true;  // long straight lines (straight_edges.hpp)
};

struct SegmentationOptions {
  Polarity polarity = Polarity::automatic;
  ThresholdMethod threshold = ThresholdMethod::hysteresis;
  // automatic: use the colour cue when the background is saturated (blue germination paper).
  ColourCue colour_cue = ColourCue::automatic;
  // Widest root expected, px; 0 = 0.5 % of the image's short side (at least 8 px).
  double max_root_width_px = 0.0;
  // Side of the window over which the background is estimated, px; 0 = 1/8 of the short side.
  double background_window_px = 0.0;
  double smoothing_sigma_px = 1.0;
  // Thresholds in units of the noise (robust sigma). Hysteresis works on the line strength
  // (line_filter.hpp): pixels above `low` are kept when connected to a pixel above `high`. Otsu
  // and adaptive work on the flattened image and use `low` as their floor.
  double low_threshold_sigma = 6.0;
  double high_threshold_sigma = 18.0;
  // Objects smaller than this are specks; 0 = 4 x max_root_width_px.
  double min_object_area_px = 0.0;
  // Root-like objects are long and thin: perimeter^2 / (4 area) is ~pi for a disc, 4 for a
  // square and (length / width) for a thin strip.
  double min_elongation = 6.0;
  // Holes smaller than this are filled (they would put loops in the skeleton); 0 = width^2.
  double max_hole_area_px = 0.0;
  bool remove_border_objects = true;
  NonRootOptions non_roots;
  // Rows above this (px, in the analysed image) hold no roots: a seed tray's lid, a tag strip.
  // Negative = off.
  int exclude_above_y_px = -1;
};

struct Segmentation {
  cv::Mat mask;  // CV_8UC1, 255 = root
  Polarity polarity = Polarity::light;  // the one used
  bool polarity_detected = false;
  bool colour_cue_used = false;
  double noise_sigma = 0.0;     // robust sigma of the flattened image (grey levels)
  double low_threshold = 0.0;   // grey levels above background
  double high_threshold = 0.0;
  int objects_kept = 0;
  int objects_removed_small = 0;   // specks and debris
  int objects_removed_shape = 0;   // compact blobs
  int objects_removed_border = 0;  // along the image border or the substrate's edge
  // What was dropped and why: the reason of every thresholded pixel that was removed
  // (RemovalReason, CV_8UC1, 0 where nothing was found or it was kept), and objects per reason.
  cv::Mat removed;
  RemovalCounts removed_objects{};
  cv::Mat substrate;                  // where roots were searched (255); empty = everywhere
  std::vector<DiscMarker> discs;      // calibration discs found, largest first
  double typical_root_radius_px = 0;  // median distance-map value on the mask's ridge
};

}  // namespace rootdem::analysis
