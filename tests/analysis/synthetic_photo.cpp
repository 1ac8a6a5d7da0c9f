#include "tests/analysis/synthetic_photo.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "tests/analysis/centreline.hpp"

namespace rootdem::analysis::testing {

SyntheticPhoto synthetic_root_photo(cv::Size size, Look look, unsigned seed, bool distractors) {
  cv::RNG rng(seed);
  const bool blue = look == Look::light_roots_on_blue_paper;
  const cv::Scalar paper = blue ? cv::Scalar(210, 68, 48) : cv::Scalar(200, 200, 200);
  const cv::Scalar root = blue ? cv::Scalar(225, 228, 232) : cv::Scalar(70, 70, 70);
  SyntheticPhoto s;
  s.photo = cv::Mat(size, CV_8UC3, paper);
  const double scale = std::min(size.width, size.height) / 1000.0;

  std::vector<cv::Point2d> main = wander({size.width * 0.5, size.height * 0.06}, CV_PI / 2, 400, 4.0 * scale, 0.04, rng, size, 20);
  s.roots.push_back(main);
  for (std::size_t i = 12; i + 10 < main.size(); i += 14) {
    const double side = (i / 14) % 2 ? 1.0 : -1.0;
    s.roots.push_back(wander(main[i], CV_PI / 2 + side * rng.uniform(0.9, 1.3), rng.uniform(20, 70), 4.0 * scale, 0.06, rng, size, 20));
  }
  const int main_width = std::max(3, static_cast<int>(std::lround(6 * scale)));
  const int lateral_width = std::max(2, static_cast<int>(std::lround(3 * scale)));
  for (std::size_t r = 0; r < s.roots.size(); ++r) {
    draw_polyline(s.photo, s.roots[r], root, r == 0 ? main_width : lateral_width);
    s.length_px += polyline_length_px(s.roots[r]);
  }
  if (distractors) {
    cv::circle(s.photo, {size.width / 6, size.height / 8}, static_cast<int>(40 * scale), root, cv::FILLED, cv::LINE_AA);
    cv::rectangle(s.photo, cv::Rect(size.width * 3 / 4, size.height / 10, static_cast<int>(120 * scale), static_cast<int>(60 * scale)),
                  root, cv::FILLED);
    // A tray edge: a bright strip along the left border.
    cv::rectangle(s.photo, cv::Rect(0, 0, static_cast<int>(10 * scale) + 2, size.height), root, cv::FILLED);
  }
  cv::Mat grain(size, CV_16SC3);
  rng.fill(grain, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(4));
  cv::Mat shaded;
  s.photo.convertTo(shaded, CV_16SC3);
  shaded += grain;
  shaded.convertTo(s.photo, CV_8UC3);
  cv::Mat light(size, CV_32FC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      const float f = 0.85f + 0.15f * static_cast<float>(x + y) / static_cast<float>(size.width + size.height);
      light.at<cv::Vec3f>(y, x) = cv::Vec3f(f, f, f);
    }
  cv::Mat f;
  s.photo.convertTo(f, CV_32FC3);
  f = f.mul(light);
  f.convertTo(s.photo, CV_8UC3);
  return s;
}

}  // namespace rootdem::analysis::testing
