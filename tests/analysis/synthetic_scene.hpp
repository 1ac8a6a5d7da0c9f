#pragma once
// Test scenes for the non-root filters: a root system with known centrelines on blue paper or a
// grey scan, and the things a photograph holds besides roots, each drawn where the test knows it
// (scan edges, a tray frame, discs, a ruler, labels, handwriting, seeds, shoots), plus laterals
// as thin and faint as a user's.
#include <opencv2/core.hpp>
#include <vector>

#include "tests/analysis/centreline.hpp"  // draw_polyline for the distractors

namespace rootdem::analysis::testing {

enum class Background { blue_paper, grey_scan };

struct SceneRoots {
  double main_width_px = 6.0;
  double lateral_width_px = 3.0;
  // Contrast of the laterals relative to the main root's (1 = as bright / as dark).
  double lateral_contrast = 1.0;
  int laterals = 10;
  unsigned seed = 1;
};

struct Scene {
  cv::Mat photo;                                 // 8-bit BGR
  std::vector<std::vector<cv::Point2d>> roots;   // centrelines; roots[0] is the main root
  std::vector<double> widths_px;                 // per root
  double length_px = 0.0;                        // sum of centreline lengths
  cv::Scalar paper, root;                        // the colours used
};

// A main root from (0.5 w, top) downwards and laterals alternating sides, slightly blurred, without
// grain yet. `top_fraction` is where the main root starts (fraction of the height).
Scene make_scene(cv::Size size, Background background, const SceneRoots& roots = {}, double top_fraction = 0.08);

// Adds photographic grain (normal, `sigma` grey levels): call it once the distractors are drawn,
// so that they look photographed too.
void add_grain(cv::Mat& photo, unsigned seed, double sigma = 3.0);

// Share of `roots` (centrelines) lying within `tolerance_px` of the mask.
double centreline_recall(const std::vector<std::vector<cv::Point2d>>& roots, const cv::Mat& mask, double tolerance_px = 3.0);

}  // namespace rootdem::analysis::testing
