#include "tests/analysis/synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace rootdem::analysis::testing {

void add_grain(cv::Mat& photo, unsigned seed, double sigma) {
  cv::RNG rng(seed * 7919u + 13u);
  cv::Mat grain(photo.size(), CV_16SC3);
  rng.fill(grain, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(sigma));
  cv::Mat shaded;
  photo.convertTo(shaded, CV_16SC3);
  shaded += grain;
  shaded.convertTo(photo, CV_8UC3);
}

Scene make_scene(cv::Size size, Background background, const SceneRoots& r, double top_fraction) {
  cv::RNG rng(r.seed);
  Scene s;
  const bool blue = background == Background::blue_paper;
  s.paper = blue ? cv::Scalar(200, 65, 45) : cv::Scalar(200, 200, 200);
  s.root = blue ? cv::Scalar(225, 228, 232) : cv::Scalar(70, 70, 70);
  s.photo = cv::Mat(size, CV_8UC3, s.paper);
  const double scale = std::min(size.width, size.height) / 600.0;
  const double margin = 0.06 * std::min(size.width, size.height);
  std::vector<cv::Point2d> main = wander({size.width * 0.5, size.height * top_fraction}, CV_PI / 2, 600, 3.0 * scale,
                                         0.03, rng, size, margin);
  s.roots.push_back(main);
  s.widths_px.push_back(r.main_width_px);
  const std::size_t stride = std::max<std::size_t>(4, main.size() / static_cast<std::size_t>(r.laterals + 2));
  for (std::size_t i = stride; i + stride / 2 < main.size() && static_cast<int>(s.roots.size()) <= r.laterals; i += stride) {
    const double side = (s.roots.size() % 2) ? 1.0 : -1.0;
    s.roots.push_back(wander(main[i], CV_PI / 2 + side * rng.uniform(0.9, 1.2), rng.uniform(25, 50), 3.0 * scale, 0.05,
                             rng, size, margin));
    s.widths_px.push_back(r.lateral_width_px);
  }
  // Laterals first, then the main root over them.
  const cv::Scalar faint = s.paper + (s.root - s.paper) * r.lateral_contrast;
  for (std::size_t k = 1; k < s.roots.size(); ++k) draw_polyline(s.photo, s.roots[k], faint, s.widths_px[k]);
  draw_polyline(s.photo, s.roots[0], s.root, s.widths_px[0]);
  for (const auto& line : s.roots) s.length_px += polyline_length_px(line);
  cv::GaussianBlur(s.photo, s.photo, cv::Size(), 0.7);
  return s;
}

double centreline_recall(const std::vector<std::vector<cv::Point2d>>& roots, const cv::Mat& mask, double tolerance_px) {
  cv::Mat near;
  const int k = 2 * static_cast<int>(std::ceil(tolerance_px)) + 1;
  cv::dilate(mask, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
  long on = 0, all = 0;
  for (const auto& root : roots)
    for (std::size_t i = 1; i < root.size(); ++i) {
      // Sample each segment every pixel.
      const int n = std::max(1, static_cast<int>(cv::norm(root[i] - root[i - 1])));
      for (int j = 0; j < n; ++j) {
        const cv::Point2d p = root[i - 1] + (root[i] - root[i - 1]) * (static_cast<double>(j) / n);
        ++all;
        on += near.at<unsigned char>(cvRound(p.y), cvRound(p.x)) != 0;
      }
    }
  return all ? static_cast<double>(on) / static_cast<double>(all) : 0.0;
}

}  // namespace rootdem::analysis::testing
