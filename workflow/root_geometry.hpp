#pragma once
// Shape measures of a simulated root read straight from its element centres: tortuosity (path
// length over end-to-end distance) of the whole root and, in a layered soil, of the part in each
// layer; equal-length arc windows either side of the layer interface (the paired meander check);
// the straight counterpart of a root (the paired D check); the depth trend of the cap reaction
// (Fig. 10).
#include <cstddef>
#include <string>
#include <vector>

#include "sim/simulation.hpp"
#include "sim/snapshot.hpp"

namespace rootdem::workflow {

struct RootGeometry {
  double path_mm = 0;
  double tortuosity = 0;         // NaN when the root has no length
  double tortuosity_top = 0;     // layered soils: the part above the interface
  double tortuosity_bottom = 0;  // and below it (NaN when the root has not reached it)
  // Meandering: the largest distance of the element centres from the straight line joining the
  // part's ends (mm); NaN for a part of fewer than two elements.
  double lateral_deviation_mm = 0;
  double lateral_deviation_top_mm = 0;
  double lateral_deviation_bottom_mm = 0;
};

RootGeometry root_geometry(const Snapshot& snap);

// Two windows of equal arc length on the root's centre line, one ending and one starting where the
// root first crosses the interface, after the first `prescribed_elements` elements (the initial
// chain, placed rather than grown). The window is as long as the shorter side allows; below
// `min_window_mm` nothing is measured and `why` says so.
struct LayerWindows {
  bool measured = false;
  std::string why;
  double window_mm = 0;          // arc length of each window
  double grown_above_mm = 0;     // grown arc length above and below the first crossing
  double grown_below_mm = 0;
  double tortuosity_top = 0;     // window arc length / window chord
  double tortuosity_bottom = 0;
  double log_ratio() const;      // ln(tortuosity_bottom / tortuosity_top)
};
inline constexpr double kMinLayerWindow_mm = 10.0;
LayerWindows layer_windows(const Snapshot& snap, std::size_t prescribed_elements, double min_window_mm = kMinLayerWindow_mm);

// The same root straightened: its disks in chain order, the same radii and the same centre-to-
// centre distances, laid on a straight line along the root's chord (N0 to cap) through the chord's
// midpoint, shifted into the box (the box is enlarged when the line is longer than it). Rendered,
// thinned and box-counted like the root, it gives the D of a line of the root's pixel length.
Snapshot straight_counterpart(const Snapshot& snap);

// Least-squares slope of cap_reaction_N against tip_depth_mm over the rows with the tip in the soil
// (depth > 0) past the first quarter of their depth range (the entry transient), in N/mm; NaN with
// fewer than 5 such rows.
double cap_reaction_depth_slope(const std::vector<TimeseriesRow>& rows);

// Time-weighted mean of cap_reaction_N over the growth (each row averages the interval since the
// previous one), N; NaN without rows past t = 0.
double cap_reaction_mean(const std::vector<TimeseriesRow>& rows);

}  // namespace rootdem::workflow
