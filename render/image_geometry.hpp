#pragma once
// The one mm -> pixel transform shared by every view, so the photo view and the mask of a snapshot
// agree pixel for pixel. Image x runs right from the box's left wall, image y runs down from the
// box top (row 0 is the top row); pixel (col, row) covers [col, col+1) x [row, row+1) in these
// continuous coordinates, so a point lands in pixel (floor(x_px), floor(y_px)).
#include <cmath>

#include "render/render_options.hpp"
#include "sim/snapshot.hpp"

namespace rootdem::render {

struct ImageGeometry {
  double scale_px_per_mm = 0;
  double margin_mm = 0;
  double box_width_mm = 0;
  double box_height_mm = 0;
  int width_px = 0;
  int height_px = 0;

  double x_px(double x_mm) const { return (x_mm + margin_mm) * scale_px_per_mm; }
  double y_px(double y_mm) const { return (box_height_mm + margin_mm - y_mm) * scale_px_per_mm; }
  double length_px(double length_mm) const { return length_mm * scale_px_per_mm; }
};

// Geometry of `snap` under `options`. Throws InputError for a degenerate box or an image beyond
// kMaxImageSidePx / kMaxImagePixels, giving the scales that would fit this box.
ImageGeometry image_geometry(const Snapshot& snap, const RenderOptions& options);

// A length or coordinate in pixels rounded to the nearest whole pixel, for drawing calls.
inline int rounded_px(double v) { return static_cast<int>(std::lround(v)); }

}  // namespace rootdem::render
