#include "analysis/koch_curve.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "analysis/subpixel_drawing.hpp"

namespace rootdem::analysis {

namespace {

// Replaces every segment by the four of the Koch generator until segments are about 1.5 px;
// the bump points to the left of each segment's direction (image y grows downwards).
std::vector<cv::Point2d> koch_iterate(std::vector<cv::Point2d> pts, double first_segment_px) {
  const double c60 = 0.5;
  const double s60 = std::sqrt(3.0) / 2.0;
  for (double segment = first_segment_px; segment / 3.0 >= 1.5; segment /= 3.0) {
    std::vector<cv::Point2d> next;
    next.reserve(pts.size() * 4);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const cv::Point2d a = pts[i];
      const cv::Point2d d = (pts[i + 1] - a) / 3.0;
      const cv::Point2d p1 = a + d;
      const cv::Point2d p2 = a + 2.0 * d;
      const cv::Point2d peak = p1 + cv::Point2d(d.x * c60 + d.y * s60, -d.x * s60 + d.y * c60);
      next.insert(next.end(), {a, p1, peak, p2});
    }
    next.push_back(pts.back());
    pts.swap(next);
  }
  return pts;
}

cv::Mat draw_polyline(int size, const std::vector<cv::Point2d>& pts) {
  cv::Mat img = cv::Mat::zeros(size, size, CV_8UC1);
  std::vector<cv::Point> poly;
  poly.reserve(pts.size());
  for (const cv::Point2d& p : pts) poly.push_back(subpixel_point(p.x, p.y));
  cv::polylines(img, poly, false, 255, 1, cv::LINE_8, kSubpixelShift);
  return img;
}

}  // namespace

cv::Mat koch_curve(int size) {
  const double margin = 2.0;
  const double width = size - 1 - 2 * margin;
  const double height = width * std::sqrt(3.0) / 6.0;
  const double base_y = 0.5 * (size - 1) + 0.5 * height;
  return draw_polyline(size, koch_iterate({{margin, base_y}, {margin + width, base_y}}, width));
}

cv::Mat koch_snowflake(int size) {
  const double margin = 2.0;
  // The snowflake is 2/sqrt(3) times taller than wide once the bumps are added; fit the height.
  const double extent = size - 1 - 2 * margin;
  const double side = extent * std::sqrt(3.0) / 2.0;
  const double h = side * std::sqrt(3.0) / 2.0;
  const double cx = 0.5 * (size - 1);
  const double top = margin + side * std::sqrt(3.0) / 6.0;  // bump above the top edge
  // Clockwise on screen so that every bump points outwards.
  const cv::Point2d a{cx - side / 2, top}, b{cx + side / 2, top}, c{cx, top + h};
  return draw_polyline(size, koch_iterate({a, b, c, a}, side));
}

}  // namespace rootdem::analysis
