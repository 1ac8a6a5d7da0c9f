#include "analysis/exact_fractals.hpp"

#include "analysis/koch_curve.hpp"
#include "analysis/subpixel_drawing.hpp"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace rootdem::analysis::testing {

cv::Mat straight_line(int size, double angle_deg) {
  cv::Mat img = cv::Mat::zeros(size, size, CV_8UC1);
  const double a = angle_deg * std::numbers::pi / 180.0;
  const double half = 0.45 * size;
  const double cx = 0.5 * (size - 1);
  const double cy = 0.5 * (size - 1);
  cv::line(img, subpixel_point(cx - half * std::cos(a), cy - half * std::sin(a)),
           subpixel_point(cx + half * std::cos(a), cy + half * std::sin(a)), 255, 1, cv::LINE_8, kSubpixelShift);
  return img;
}

cv::Mat circle_outline(int size) {
  cv::Mat img = cv::Mat::zeros(size, size, CV_8UC1);
  const double c = 0.5 * (size - 1);
  cv::circle(img, subpixel_point(c, c), static_cast<int>(std::lround(0.45 * size * kSubpixelScale)), 255, 1, cv::LINE_8,
             kSubpixelShift);
  return img;
}

cv::Mat filled_square(int size, int side, int offset) {
  cv::Mat img = cv::Mat::zeros(size, size, CV_8UC1);
  img(cv::Rect(offset, offset, side, side)).setTo(255);
  return img;
}

// The Koch curves live in the analysis library: the validation report box-counts them too.
cv::Mat koch_curve(int size) { return analysis::koch_curve(size); }

cv::Mat koch_snowflake(int size) { return analysis::koch_snowflake(size); }

cv::Mat sierpinski_gasket(int size) {
  cv::Mat img = cv::Mat::zeros(size, size, CV_8UC1);
  const double margin = 1.0;
  const double side = size - 1 - 2 * margin;
  const double h = side * std::sqrt(3.0) / 2.0;
  const double top = 0.5 * (size - 1) - 0.5 * h;
  struct Tri {
    cv::Point2d a, b, c;
  };
  std::vector<Tri> tris{{{margin, top + h}, {margin + side, top + h}, {margin + side / 2, top}}};
  double tri_side = side;
  while (tri_side / 2.0 >= 2.0) {
    std::vector<Tri> next;
    next.reserve(tris.size() * 3);
    for (const Tri& t : tris) {
      const cv::Point2d ab = (t.a + t.b) / 2.0, bc = (t.b + t.c) / 2.0, ca = (t.c + t.a) / 2.0;
      next.push_back({t.a, ab, ca});
      next.push_back({ab, t.b, bc});
      next.push_back({ca, bc, t.c});
    }
    tris.swap(next);
    tri_side /= 2.0;
  }
  for (const Tri& t : tris) {
    const cv::Point v[3] = {subpixel_point(t.a.x, t.a.y), subpixel_point(t.b.x, t.b.y), subpixel_point(t.c.x, t.c.y)};
    cv::fillConvexPoly(img, v, 3, 255, cv::LINE_8, kSubpixelShift);
  }
  return img;
}

cv::Mat sierpinski_pascal(int size) {
  cv::Mat img = cv::Mat::zeros(size, size, CV_8UC1);
  for (int y = 0; y < size; ++y) {
    auto* row = img.ptr<unsigned char>(y);
    for (int x = 0; x < size; ++x) row[x] = (x & y) == 0 ? 255 : 0;
  }
  return img;
}

cv::Mat vicsek_fractal(int size) {
  int level = 0;
  long cells = 1;
  while (cells * 3 <= size) {
    cells *= 3;
    ++level;
  }
  auto kept = [level](long cx, long cy) {
    for (int i = 0; i < level; ++i) {
      if (cx % 3 != 1 && cy % 3 != 1) return false;
      cx /= 3;
      cy /= 3;
    }
    return true;
  };
  cv::Mat img = cv::Mat::zeros(size, size, CV_8UC1);
  for (int y = 0; y < size; ++y) {
    const long cy = static_cast<long>((y + 0.5) * cells / size);
    auto* row = img.ptr<unsigned char>(y);
    for (int x = 0; x < size; ++x) row[x] = kept(static_cast<long>((x + 0.5) * cells / size), cy) ? 255 : 0;
  }
  return img;
}

}  // namespace rootdem::analysis::testing
