#pragma once
// Small builders and measurements shared by the render tests (and the report tests that draw).
#include <opencv2/core.hpp>

#include "render/render_options.hpp"
#include "sim/snapshot.hpp"
#include "tests/support/temp_dir.hpp"

namespace rootdem::render::testing {

inline Snapshot empty_box(double width_mm, double height_mm, double surface_y_mm) {
  Snapshot s;
  s.box_width_mm = width_mm;
  s.box_height_mm = height_mm;
  s.surface_y_mm = surface_y_mm;
  return s;
}

inline void add_disk(Snapshot& s, double x_mm, double y_mm, double r_mm, DiskKind kind, std::uint8_t layer = 0,
                     std::uint8_t size_class = 0) {
  SnapshotDisk d;
  d.x_mm = static_cast<float>(x_mm);
  d.y_mm = static_cast<float>(y_mm);
  d.radius_mm = static_cast<float>(r_mm);
  d.kind = kind;
  d.layer = layer;
  d.size_class = size_class;
  if (kind == DiskKind::Root) s.root_chain.push_back(static_cast<std::uint32_t>(s.disks.size()));
  s.disks.push_back(d);
}

// Centroid (x right, y down, pixel centres at +0.5) of the non-zero pixels of an 8-bit mask.
inline cv::Point2d centroid_px(const cv::Mat& mask) {
  double sx = 0, sy = 0, n = 0;
  for (int r = 0; r < mask.rows; ++r)
    for (int c = 0; c < mask.cols; ++c)
      if (mask.at<std::uint8_t>(r, c)) {
        sx += c + 0.5;
        sy += r + 0.5;
        n += 1;
      }
  return {sx / n, sy / n};
}

// Options at `scale_px_per_mm`, everything else at its default.
inline RenderOptions at_scale(double scale_px_per_mm) {
  RenderOptions o;
  o.scale_px_per_mm = scale_px_per_mm;
  return o;
}

using rootdem::test::TempDir;

}  // namespace rootdem::render::testing
