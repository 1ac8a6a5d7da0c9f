#include "tests/analysis/centreline.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace rootdem::analysis::testing {

std::vector<cv::Point2d> wander(cv::Point2d p, double angle_rad, int steps, double step_px, double jitter_rad,
                                cv::RNG& rng, cv::Size size, double margin_px) {
  std::vector<cv::Point2d> line{p};
  for (int i = 0; i < steps; ++i) {
    angle_rad += rng.gaussian(jitter_rad);
    p += step_px * cv::Point2d(std::cos(angle_rad), std::sin(angle_rad));
    if (p.x < margin_px || p.y < margin_px || p.x > size.width - margin_px || p.y > size.height - margin_px) break;
    line.push_back(p);
  }
  return line;
}

double polyline_length_px(const std::vector<cv::Point2d>& line) {
  double l = 0;
  for (std::size_t i = 1; i < line.size(); ++i) l += cv::norm(line[i] - line[i - 1]);
  return l;
}

void draw_polyline(cv::Mat& image, const std::vector<cv::Point2d>& line, const cv::Scalar& colour, double width_px) {
  const int thickness = std::max(1, static_cast<int>(std::lround(width_px)));
  // Four fractional bits: the vertices keep a sixteenth of a pixel.
  for (std::size_t i = 1; i < line.size(); ++i)
    cv::line(image, cv::Point(cvRound(line[i - 1].x * 16), cvRound(line[i - 1].y * 16)),
             cv::Point(cvRound(line[i].x * 16), cvRound(line[i].y * 16)), colour, thickness, cv::LINE_AA, 4);
}

}  // namespace rootdem::analysis::testing
