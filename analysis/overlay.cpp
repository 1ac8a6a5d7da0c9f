#include "analysis/overlay.hpp"

#include <algorithm>
#include <string>
#include <opencv2/imgproc.hpp>

#include "analysis/image_io.hpp"

namespace rootdem::analysis {

namespace {

// Lines are drawn thicker on large images so they stay visible when the PNG is viewed scaled.
int stroke_for(cv::Size size) { return std::max(1, std::max(size.width, size.height) / 1200); }

void paint(cv::Mat& bgr, const cv::Mat& layer, cv::Point origin, int stroke, const cv::Scalar& colour) {
  if (layer.empty()) return;
  cv::Mat thick = layer;
  if (stroke > 1) cv::dilate(layer, thick, cv::getStructuringElement(cv::MORPH_ELLIPSE, {stroke, stroke}));
  bgr(cv::Rect(origin, layer.size())).setTo(colour, thick);
}

}  // namespace

cv::Mat dimmed_bgr(const cv::Mat& image, double brightness) {
  cv::Mat bgr;
  if (image.channels() == 1) {
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  } else {
    bgr = image.clone();
  }
  bgr.convertTo(bgr, -1, brightness, 0);
  return bgr;
}

cv::Mat render_overlay(const Analysis& a) {
  cv::Mat bgr = dimmed_bgr(a.images.image, 0.6);
  const int stroke = stroke_for(bgr.size());
  const cv::Point o = a.images.origin;
  paint(bgr, a.images.trace, o, stroke + 2, cv::Scalar(0, 220, 255));
  paint(bgr, a.images.skeleton, o, stroke, cv::Scalar(0, 0, 255));
  const int r = 2 + 2 * stroke;
  for (const cv::Point& p : a.measurement.skeleton.branch_point_centres)
    cv::circle(bgr, p + o, r, cv::Scalar(255, 128, 0), stroke, cv::LINE_AA);
  for (const cv::Point& p : a.measurement.skeleton.tip_points) cv::circle(bgr, p + o, r, cv::Scalar(0, 255, 0), stroke, cv::LINE_AA);
  if (a.measurement.roi) cv::rectangle(bgr, *a.measurement.roi, cv::Scalar(255, 255, 0), stroke);
  return bgr;
}

void write_overlay(const std::filesystem::path& path, const Analysis& a) { write_png_atomic(path, render_overlay(a)); }

cv::Mat render_debug_overlay(const Analysis& a) {
  // Darker than the plain overlay: the removed objects' colours must show on it too.
  cv::Mat bgr = dimmed_bgr(a.images.image, 0.45);
  const int stroke = stroke_for(bgr.size());
  const cv::Point o = a.images.origin;
  const cv::Rect region(o, a.images.mask.size());
  if (!a.images.substrate.empty()) {
    // Outside the substrate: tinted with the frame colour, half strength.
    cv::Mat tint(region.size(), CV_8UC3, overlay_colour(RemovalReason::frame) * 0.35);
    cv::Mat view = bgr(region);
    cv::Mat blended;
    cv::addWeighted(view, 1.0, tint, 1.0, 0.0, blended);
    blended.copyTo(view, a.images.substrate == 0);
  }
  if (a.measurement.roi) {
    // Outside the ROI: excluded.
    cv::Mat outside(bgr.size(), CV_8UC1, cv::Scalar(255));
    outside(region).setTo(0);
    bgr.setTo(overlay_colour(RemovalReason::excluded), outside);
  }
  paint(bgr, a.images.mask, o, 1, cv::Scalar(235, 235, 235));
  RemovalCounts counts{};
  if (!a.images.removed.empty()) {
    counts = count_removed_objects(a.images.removed);
    for (int r = 1; r < kRemovalReasons; ++r) {
      const cv::Mat these = a.images.removed == r;
      if (cv::countNonZero(these) > 0) paint(bgr, these, o, stroke + 1, overlay_colour(static_cast<RemovalReason>(r)));
    }
  }
  paint(bgr, a.images.skeleton, o, stroke, cv::Scalar(0, 0, 255));
  if (a.measurement.segmentation)
    for (const DiscMarker& d : a.measurement.segmentation->discs)
      cv::circle(bgr, cv::Point(cvRound(d.centre.x) + o.x, cvRound(d.centre.y) + o.y), cvRound(d.diameter_px / 2 + 3 * stroke),
                 overlay_colour(RemovalReason::disc_marker), 2 * stroke, cv::LINE_AA);
  // Legend: one line per reason with its object count.
  const double font = 0.45 * std::max(1, stroke);
  const int line = static_cast<int>(20 * std::max(1, stroke));
  int y = line;
  auto legend = [&](const std::string& text, const cv::Scalar& colour) {
    cv::putText(bgr, text, {8, y}, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0), 3 * std::max(1, stroke), cv::LINE_AA);
    cv::putText(bgr, text, {8, y}, cv::FONT_HERSHEY_SIMPLEX, font, colour, std::max(1, stroke), cv::LINE_AA);
    y += line;
  };
  legend("kept (skeleton red)", cv::Scalar(235, 235, 235));
  for (int r = 1; r < kRemovalReasons; ++r)
    if (counts[static_cast<std::size_t>(r)] > 0)
      legend(std::string(to_string(static_cast<RemovalReason>(r))) + ": " + std::to_string(counts[static_cast<std::size_t>(r)]),
             overlay_colour(static_cast<RemovalReason>(r)));
  if (!a.images.substrate.empty()) legend("tinted: off the substrate", overlay_colour(RemovalReason::frame));
  return bgr;
}

void write_debug_overlay(const std::filesystem::path& path, const Analysis& a) {
  write_png_atomic(path, render_debug_overlay(a));
}

}  // namespace rootdem::analysis
