#include "render/photo_annotations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "render/photo_palette.hpp"

namespace rootdem::render {

namespace {

cv::Scalar bgr(const Rgb& c) { return cv::Scalar(c.b * 255.0, c.g * 255.0, c.r * 255.0); }

// The frame lies inside the box edge, where the walls are, so it never needs a margin.
void draw_frame(cv::Mat& img, const ImageGeometry& g) {
  const int t = std::max(1, rounded_px(g.length_px(0.5)));
  const int x0 = rounded_px(g.x_px(0)), x1 = rounded_px(g.x_px(g.box_width_mm));
  const int y0 = rounded_px(g.y_px(g.box_height_mm)), y1 = rounded_px(g.y_px(0));
  const cv::Scalar c = bgr(kFrameColour);
  const cv::Rect sides[] = {{x0, y0, x1 - x0, t}, {x0, y1 - t, x1 - x0, t}, {x0, y0, t, y1 - y0}, {x1 - t, y0, t, y1 - y0}};
  for (const auto& r : sides) cv::rectangle(img, r & cv::Rect(0, 0, img.cols, img.rows), c, cv::FILLED);
}

// Top left of the box, usually in the air above the soil surface.
void draw_scale_bar(cv::Mat& img, const ImageGeometry& g) {
  const double length_mm = scale_bar_length_mm(g.box_width_mm);
  const double inset_mm = 0.03 * g.box_width_mm;
  const double thickness_mm = 0.008 * g.box_width_mm;
  const int x = rounded_px(g.x_px(inset_mm));
  const int y = rounded_px(g.y_px(g.box_height_mm - inset_mm));
  const int w = std::max(1, rounded_px(g.length_px(length_mm)));
  const int h = std::max(2, rounded_px(g.length_px(thickness_mm)));
  const cv::Scalar c = bgr(kScaleBarColour);
  cv::rectangle(img, cv::Rect(x, y, w, h) & cv::Rect(0, 0, img.cols, img.rows), c, cv::FILLED);

  char label[32];
  std::snprintf(label, sizeof label, "%g mm", length_mm);
  // Hershey simplex capitals are about 22 px tall at font scale 1.
  const double text_px = std::max(8.0, g.length_px(0.025 * g.box_width_mm));
  const double font_scale = text_px / 22.0;
  const int stroke = std::max(1, rounded_px(font_scale * 1.6));
  const cv::Point origin(x + w + rounded_px(text_px * 0.5), y + h / 2 + rounded_px(text_px / 2));
  cv::putText(img, label, origin, cv::FONT_HERSHEY_SIMPLEX, font_scale, c, stroke, cv::LINE_AA);
}

}  // namespace

double scale_bar_length_mm(double box_width_mm) {
  const double target = box_width_mm / 5.0;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (double step : {5.0, 2.0, 1.0})
    if (step * decade <= target) return step * decade;
  return decade;
}

void draw_photo_annotations(cv::Mat& photo_bgr, const ImageGeometry& g, const RenderOptions& options) {
  if (options.frame) draw_frame(photo_bgr, g);
  if (options.scale_bar) draw_scale_bar(photo_bgr, g);
}

}  // namespace rootdem::render
