#include "analysis/box_dimension.hpp"

#include <algorithm>
#include <cmath>
#include <gsl/gsl_cdf.h>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "analysis/line_fit.hpp"
#include "analysis/sample_median.hpp"

namespace rootdem::analysis {

namespace {

std::string format_number(double v, int precision) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(precision);
  out << v;
  return out.str();
}

double decades(double lo, double hi) { return std::log10(hi / lo); }

// Minus the slope of ln N over the sizes within the window around each size.
std::vector<double> local_dimensions(const std::vector<double>& x, const std::vector<double>& y, double half_window) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> wx, wy;
    for (std::size_t j = 0; j < n; ++j) {
      if (std::abs(x[j] - x[i]) <= half_window + 1e-9) {
        wx.push_back(x[j]);
        wy.push_back(y[j]);
      }
    }
    if (wx.size() >= 3) {
      d[i] = -fit_line(wx, wy).slope;
    } else {
      const std::size_t a = i == 0 ? 0 : i - 1;
      const std::size_t b = i == 0 ? 1 : i;
      d[i] = -(y[b] - y[a]) / (x[b] - x[a]);
    }
  }
  return d;
}

struct Range {
  int first;
  int last;
};

bool wide_enough(const std::vector<double>& sizes, Range r, const FitRangeOptions& o) {
  return r.last - r.first + 1 >= o.min_sizes &&
         decades(sizes[static_cast<std::size_t>(r.first)], sizes[static_cast<std::size_t>(r.last)]) >= o.min_decades - 1e-9;
}

// Trims the range's ends while their local slope departs from the range's median local slope.
Range straight_part(const std::vector<double>& sizes, const std::vector<double>& local, Range r, const FitRangeOptions& o) {
  while (true) {
    const std::vector<double> inside(local.begin() + r.first, local.begin() + r.last + 1);
    const double med = sample_median(inside);
    const double dev_first = std::abs(local[static_cast<std::size_t>(r.first)] - med);
    const double dev_last = std::abs(local[static_cast<std::size_t>(r.last)] - med);
    const bool can_trim_first = wide_enough(sizes, {r.first + 1, r.last}, o);
    const bool can_trim_last = wide_enough(sizes, {r.first, r.last - 1}, o);
    const bool trim_first = dev_first > o.max_local_slope_deviation && can_trim_first;
    const bool trim_last = dev_last > o.max_local_slope_deviation && can_trim_last;
    if (trim_first && (!trim_last || dev_first >= dev_last)) {
      ++r.first;
    } else if (trim_last) {
      --r.last;
    } else {
      return r;
    }
  }
}

}  // namespace

const char* to_string(GridStatistic s) {
  switch (s) {
    case GridStatistic::tight_frame: return "tight-frame";
    case GridStatistic::minimum: return "minimum";
    case GridStatistic::mean: return "mean";
  }
  return "?";
}

double stroke_width_px(const cv::Mat& binary) {
  const double area = cv::countNonZero(binary);
  if (area == 0) return 0.0;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(binary != 0, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  double perimeter = 0;
  for (const auto& c : contours) perimeter += c.size() == 1 ? 2.0 : cv::arcLength(c, true);
  return perimeter > 0 ? 2.0 * area / perimeter : 1.0;
}

BoxDimension box_dimension_from_counts(const BoxCounts& counts, const FitRangeOptions& o, double stroke_width) {
  if (counts.sizes_px.size() != counts.counts.size())
    throw std::invalid_argument("box_dimension_from_counts: sizes and counts differ in length");
  BoxDimension r;
  // The fitted counts, and the two extreme grid statistics (tight frame and minimum over
  // positions) whose slopes over the same range give the grid-position error. Counts made without
  // a tight-frame or mean record fall back to the minimum.
  const std::size_t n_sizes = counts.counts.size();
  const bool have_unshifted = counts.counts_unshifted.size() == n_sizes;
  const bool have_mean = counts.counts_mean.size() == n_sizes;
  std::vector<double> fitted(n_sizes), minimum(n_sizes), tight(n_sizes);
  for (std::size_t i = 0; i < n_sizes; ++i) {
    minimum[i] = static_cast<double>(counts.counts[i]);
    tight[i] = have_unshifted ? static_cast<double>(counts.counts_unshifted[i]) : minimum[i];
    switch (o.statistic) {
      case GridStatistic::tight_frame: fitted[i] = tight[i]; break;
      case GridStatistic::minimum: fitted[i] = minimum[i]; break;
      case GridStatistic::mean: fitted[i] = have_mean ? counts.counts_mean[i] : minimum[i]; break;
    }
  }
  r.box_sizes_px = counts.sizes_px;
  r.box_counts = fitted;
  r.frame = counts.frame;
  r.foreground_px = counts.foreground_px;
  if (counts.foreground_px == 0 || counts.sizes_px.empty()) {
    r.status = counts.foreground_px == 0 ? "unreliable: no foreground pixels to count"
                                         : "unreliable: the object is too small for any box size";
    return r;
  }
  const std::size_t n = counts.sizes_px.size();
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(counts.sizes_px[i] > 0) || !(fitted[i] >= 1))
      throw std::invalid_argument("box_dimension_from_counts: sizes must be > 0 and counts >= 1");
    x[i] = std::log(counts.sizes_px[i]);
    y[i] = std::log(fitted[i]);
  }
  r.local_dimension = local_dimensions(x, y, o.local_slope_half_window_octaves * std::log(2.0));

  const bool fixed = o.fixed_min_px > 0 && o.fixed_max_px > 0;
  r.stroke_width_px = stroke_width;
  const double lo = fixed ? o.fixed_min_px : std::max(o.smallest_fit_px, o.smallest_fit_stroke_widths * stroke_width);
  const double hi = fixed ? o.fixed_max_px : counts.sizes_px.back();
  Range range{-1, -1};
  for (std::size_t i = 0; i < n; ++i) {
    if (counts.sizes_px[i] >= lo * (1 - 1e-9) && counts.sizes_px[i] <= hi * (1 + 1e-9)) {
      if (range.first < 0) range.first = static_cast<int>(i);
      range.last = static_cast<int>(i);
    }
  }
  const int span_px = std::max(counts.frame.width, counts.frame.height);
  if (range.first < 0 || range.last - range.first + 1 < 3) {
    r.status = "unreliable: the object's frame is " + std::to_string(span_px) + " px, leaving " +
               std::to_string(range.first < 0 ? 0 : range.last - range.first + 1) + " box sizes from " +
               format_number(lo, 1) + " px (need " + std::to_string(o.min_sizes) + " over " +
               format_number(o.min_decades, 1) + " decade)";
    return r;
  }
  if (!fixed && wide_enough(counts.sizes_px, range, o)) range = straight_part(counts.sizes_px, r.local_dimension, range, o);

  const std::vector<double> fx(x.begin() + range.first, x.begin() + range.last + 1);
  const std::vector<double> fy(y.begin() + range.first, y.begin() + range.last + 1);
  const LineFit fit = fit_line(fx, fy);
  const auto np = static_cast<double>(fx.size());

  double ss = 0, lag = 0;
  std::vector<double> res(fx.size());
  for (std::size_t i = 0; i < fx.size(); ++i) {
    res[i] = fy[i] - (fit.intercept + fit.slope * fx[i]);
    ss += res[i] * res[i];
  }
  for (std::size_t i = 0; i + 1 < fx.size(); ++i) lag += res[i] * res[i + 1];
  const double r1 = ss > 0 ? std::clamp(lag / ss, 0.0, 0.999) : 0.0;
  const double n_eff = std::clamp(np * (1 - r1) / (1 + r1), 3.0, np);
  const double se = fit.slope_standard_error * std::sqrt((np - 2) / (n_eff - 2));
  double grid_error = 0.0;
  if (have_unshifted) {
    std::vector<double> ty, my;
    for (int i = range.first; i <= range.last; ++i) {
      ty.push_back(std::log(tight[static_cast<std::size_t>(i)]));
      my.push_back(std::log(minimum[static_cast<std::size_t>(i)]));
    }
    grid_error = std::abs(fit_line(fx, my).slope - fit_line(fx, ty).slope);
  }
  double range_error = 0.0;
  if (fx.size() >= 6) {
    const std::size_t mid = fx.size() / 2;
    const LineFit lower = fit_line({fx.begin(), fx.begin() + mid + 1}, {fy.begin(), fy.begin() + mid + 1});
    const LineFit upper = fit_line({fx.begin() + mid, fx.end()}, {fy.begin() + mid, fy.end()});
    range_error = 0.5 * std::abs(lower.slope - upper.slope);
  }
  const double stat_half = gsl_cdf_tdist_Pinv(0.975, n_eff - 2) * se;
  const double range_half = o.ci_range_weight * range_error;
  const double half = std::sqrt(stat_half * stat_half + grid_error * grid_error + range_half * range_half);

  r.has_estimate = true;
  r.fractal_dimension = -fit.slope;
  r.ci95_low = r.fractal_dimension - half;
  r.ci95_high = r.fractal_dimension + half;
  r.r_squared = fit.r_squared;
  r.slope_standard_error = se;
  r.intercept = fit.intercept;
  r.effective_points = n_eff;
  r.grid_position_error = grid_error;
  r.range_error = range_error;
  r.fit_first = range.first;
  r.fit_last = range.last;
  r.fit_min_px = counts.sizes_px[static_cast<std::size_t>(range.first)];
  r.fit_max_px = counts.sizes_px[static_cast<std::size_t>(range.last)];
  r.fit_points = range.last - range.first + 1;
  r.fit_decades = decades(r.fit_min_px, r.fit_max_px);

  std::vector<std::string> why;
  if (r.fit_points < o.min_sizes)
    why.push_back("only " + std::to_string(r.fit_points) + " usable box sizes (need " + std::to_string(o.min_sizes) + ")");
  if (r.fit_decades < o.min_decades - 1e-9)
    why.push_back("fit range " + format_number(r.fit_min_px, 1) + "-" + format_number(r.fit_max_px, 1) + " px spans " +
                  format_number(r.fit_decades, 2) + " decades (need " + format_number(o.min_decades, 1) + ")");
  if (why.empty()) {
    r.status = "ok";
  } else {
    r.status = "unreliable: " + why.front();
    for (std::size_t i = 1; i < why.size(); ++i) r.status += "; " + why[i];
  }
  return r;
}

BoxDimension box_counting_dimension(const cv::Mat& binary, const BoxDimensionOptions& options) {
  const double stroke = options.fit.smallest_fit_stroke_widths > 0 ? stroke_width_px(binary) : 0.0;
  return box_dimension_from_counts(count_boxes(binary, options.counting), options.fit, stroke);
}

}  // namespace rootdem::analysis
