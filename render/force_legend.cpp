#include "render/force_legend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace rootdem::render {

namespace {

// `align`: 0 left, 0.5 centred, 1 right of the anchor.
void label(cv::Mat& img, const char* text, cv::Point anchor, double text_px, double align) {
  // Hershey simplex capitals are about 22 px tall at font scale 1 (as the photo's scale bar).
  const double font_scale = text_px / 22.0;
  const int stroke = std::max(1, rounded_px(font_scale * 1.6));
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font_scale, stroke, &baseline);
  const cv::Point origin(anchor.x - rounded_px(align * size.width), anchor.y);
  cv::putText(img, text, origin, cv::FONT_HERSHEY_SIMPLEX, font_scale, cv::Scalar(242, 242, 242), stroke, cv::LINE_AA);
}

// Text height of the bar's labels, as the photo's scale bar sizes its label.
double label_px(const ImageGeometry& g) { return std::max(8.0, g.length_px(0.025 * g.box_width_mm)); }

}  // namespace

// The title sits above the bar, inside the frame: the bar starts a line of text below the inset.
cv::Rect force_colour_bar_rect(const ImageGeometry& g) {
  const double inset_mm = 0.03 * g.box_width_mm;
  const int length = std::max(16, rounded_px(g.length_px(0.3 * g.box_width_mm)));
  const int height = std::max(4, rounded_px(g.length_px(0.012 * g.box_width_mm)));
  const int x1 = rounded_px(g.x_px(g.box_width_mm - inset_mm));
  const int y0 = rounded_px(g.y_px(g.box_height_mm - inset_mm) + 1.5 * label_px(g));
  return {x1 - length, y0, length, height};
}

void draw_force_colour_bar(cv::Mat& img, const ImageGeometry& g, const ForceViewOptions& o) {
  const cv::Rect bar = force_colour_bar_rect(g);
  const cv::Rect image(0, 0, img.cols, img.rows);
  for (int c = 0; c < bar.width; ++c) {
    const Rgb8 colour = colour_at(o.colour_map, (c + 0.5) / bar.width);
    const cv::Rect column = cv::Rect(bar.x + c, bar.y, 1, bar.height) & image;
    if (column.area() > 0) img(column).setTo(cv::Scalar(colour.b, colour.g, colour.r));
  }
  const double text_px = label_px(g);
  const int below = bar.y + bar.height + rounded_px(text_px * 1.3);
  char text[64];
  label(img, "0", {bar.x, below}, text_px, 0.0);
  std::snprintf(text, sizeof text, ">= %g N", o.force_scale_N);
  label(img, text, {bar.x + bar.width, below}, text_px, 1.0);
  // Right-aligned with the bar: the title is wider than the bar and, centred, ran off the frame.
  label(img, "contact normal force", {bar.x + bar.width, bar.y - rounded_px(text_px * 0.4)}, text_px, 1.0);
}

}  // namespace rootdem::render
