#include "workflow/root_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <gsl/gsl_fit.h>
#include <limits>

#include "workflow/not_a_number.hpp"

namespace rootdem::workflow {

namespace {

struct Polyline {
  std::vector<double> x, y;
  double path() const {
    double p = 0;
    for (std::size_t k = 1; k < x.size(); ++k) p += std::hypot(x[k] - x[k - 1], y[k] - y[k - 1]);
    return p;
  }
  double tortuosity() const {
    if (x.size() < 2) return kNaN;
    const double chord = std::hypot(x.back() - x.front(), y.back() - y.front());
    return chord > 0 ? path() / chord : kNaN;
  }
  double lateral_deviation() const {
    if (x.size() < 2) return kNaN;
    const double cx = x.back() - x.front(), cy = y.back() - y.front();
    const double chord = std::hypot(cx, cy);
    double worst = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double dx = x[k] - x.front(), dy = y[k] - y.front();
      worst = std::max(worst, chord > 0 ? std::fabs(dx * cy - dy * cx) / chord : std::hypot(dx, dy));
    }
    return worst;
  }
};

// A polyline parametrised by arc length: the point at arc s (clamped to the ends).
struct ArcLine {
  std::vector<double> x, y, s;
  explicit ArcLine(const Polyline& p) : x(p.x), y(p.y), s(p.x.size(), 0.0) {
    for (std::size_t k = 1; k < x.size(); ++k) s[k] = s[k - 1] + std::hypot(x[k] - x[k - 1], y[k] - y[k - 1]);
  }
  double length() const { return s.empty() ? 0.0 : s.back(); }
  std::pair<double, double> at(double a) const {
    if (a <= 0) return {x.front(), y.front()};
    if (a >= length()) return {x.back(), y.back()};
    const auto k = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), a) - s.begin());  // s[k-1] <= a < s[k]
    const double f = (a - s[k - 1]) / (s[k] - s[k - 1]);
    return {x[k - 1] + f * (x[k] - x[k - 1]), y[k - 1] + f * (y[k] - y[k - 1])};
  }
  // Tortuosity of the window [a, b] of arc: (b − a) / chord.
  double window_tortuosity(double a, double b) const {
    const auto [xa, ya] = at(a);
    const auto [xb, yb] = at(b);
    const double chord = std::hypot(xb - xa, yb - ya);
    return chord > 0 ? (b - a) / chord : std::numeric_limits<double>::infinity();
  }
};

}  // namespace

RootGeometry root_geometry(const Snapshot& snap) {
  Polyline all, top, bottom;
  for (auto idx : snap.root_chain) {
    const auto& d = snap.disks[idx];
    all.x.push_back(d.x_mm);
    all.y.push_back(d.y_mm);
    if (snap.interface_y_mm) {
      Polyline& part = d.y_mm >= *snap.interface_y_mm ? top : bottom;
      part.x.push_back(d.x_mm);
      part.y.push_back(d.y_mm);
    }
  }
  RootGeometry g;
  g.path_mm = all.path();
  g.tortuosity = all.tortuosity();
  g.tortuosity_top = snap.interface_y_mm ? top.tortuosity() : kNaN;
  g.tortuosity_bottom = snap.interface_y_mm ? bottom.tortuosity() : kNaN;
  g.lateral_deviation_mm = all.lateral_deviation();
  g.lateral_deviation_top_mm = snap.interface_y_mm ? top.lateral_deviation() : kNaN;
  g.lateral_deviation_bottom_mm = snap.interface_y_mm ? bottom.lateral_deviation() : kNaN;
  return g;
}

double LayerWindows::log_ratio() const { return std::log(tortuosity_bottom / tortuosity_top); }

LayerWindows layer_windows(const Snapshot& snap, std::size_t prescribed, double min_window_mm) {
  LayerWindows w;
  if (!snap.interface_y_mm) {
    w.why = "the soil has no layer interface";
    return w;
  }
  // The grown part starts at the last prescribed element (the first grown one is bonded to it).
  Polyline grown;
  const std::size_t first = prescribed > 0 ? prescribed - 1 : 0;
  for (std::size_t k = first; k < snap.root_chain.size(); ++k) {
    const auto& d = snap.disks[snap.root_chain[k]];
    grown.x.push_back(d.x_mm);
    grown.y.push_back(d.y_mm);
  }
  if (grown.x.size() < 2) {
    w.why = "the root grew no element beyond its initial chain";
    return w;
  }
  const double yi = *snap.interface_y_mm;
  if (grown.y.front() < yi) {
    w.why = "the grown root starts below the interface";
    return w;
  }
  const ArcLine line(grown);
  std::size_t k = 1;
  while (k < grown.y.size() && grown.y[k] >= yi) ++k;
  if (k == grown.y.size()) {
    w.grown_above_mm = line.length();
    w.why = "the root did not reach the bottom layer (tip " + std::to_string(grown.y.back() - yi) + " mm above the interface)";
    return w;
  }
  // Crossing between points k − 1 (above) and k (below), interpolated in arc length.
  const double f = (grown.y[k - 1] - yi) / (grown.y[k - 1] - grown.y[k]);
  const double crossing = line.s[k - 1] + f * (line.s[k] - line.s[k - 1]);
  w.grown_above_mm = crossing;
  w.grown_below_mm = line.length() - crossing;
  w.window_mm = std::min(w.grown_above_mm, w.grown_below_mm);
  if (w.window_mm < min_window_mm) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "grown root %.1f mm above and %.1f mm below the interface: windows shorter than %.0f mm",
                  w.grown_above_mm, w.grown_below_mm, min_window_mm);
    w.why = buf;
    return w;
  }
  w.tortuosity_top = line.window_tortuosity(crossing - w.window_mm, crossing);
  w.tortuosity_bottom = line.window_tortuosity(crossing, crossing + w.window_mm);
  w.measured = std::isfinite(w.tortuosity_top) && std::isfinite(w.tortuosity_bottom);
  if (!w.measured) w.why = "a window closes on itself (zero chord)";
  return w;
}

Snapshot straight_counterpart(const Snapshot& snap) {
  Snapshot s;
  s.t_sim_s = snap.t_sim_s;
  s.t_exp_h = snap.t_exp_h;
  s.box_width_mm = snap.box_width_mm;
  s.box_height_mm = snap.box_height_mm;
  s.surface_y_mm = snap.surface_y_mm;
  const auto& chain = snap.root_chain;
  if (chain.empty()) return s;
  const SnapshotDisk& a = snap.disks[chain.front()];
  const SnapshotDisk& b = snap.disks[chain.back()];
  double dx = b.x_mm - a.x_mm, dy = b.y_mm - a.y_mm;
  const double chord = std::hypot(dx, dy);
  if (chord > 1e-9) {
    dx /= chord;
    dy /= chord;
  } else {
    dx = 0;
    dy = -1;
  }
  std::vector<double> arc(chain.size(), 0.0);
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const auto& p = snap.disks[chain[k - 1]];
    const auto& q = snap.disks[chain[k]];
    arc[k] = arc[k - 1] + std::hypot(double(q.x_mm) - p.x_mm, double(q.y_mm) - p.y_mm);
  }
  const double length = arc.back();
  const double mx = 0.5 * (a.x_mm + b.x_mm), my = 0.5 * (a.y_mm + b.y_mm);
  std::vector<double> x(chain.size()), y(chain.size());
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300, rmax = 0;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    x[k] = mx + (arc[k] - 0.5 * length) * dx;
    y[k] = my + (arc[k] - 0.5 * length) * dy;
    const double r = snap.disks[chain[k]].radius_mm;
    rmax = std::max(rmax, r);
    xmin = std::min(xmin, x[k] - r);
    xmax = std::max(xmax, x[k] + r);
    ymin = std::min(ymin, y[k] - r);
    ymax = std::max(ymax, y[k] + r);
  }
  // Into the box: enlarge it where the line is longer than the box, then shift the line inside.
  s.box_width_mm = std::max(s.box_width_mm, xmax - xmin + 2 * rmax);
  s.box_height_mm = std::max(s.box_height_mm, ymax - ymin + 2 * rmax);
  const double sx = xmin < 0 ? -xmin + rmax : xmax > s.box_width_mm ? s.box_width_mm - xmax - rmax : 0.0;
  const double sy = ymin < 0 ? -ymin + rmax : ymax > s.box_height_mm ? s.box_height_mm - ymax - rmax : 0.0;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    SnapshotDisk d = snap.disks[chain[k]];
    d.x_mm = static_cast<float>(x[k] + sx);
    d.y_mm = static_cast<float>(y[k] + sy);
    s.root_chain.push_back(static_cast<std::uint32_t>(s.disks.size()));
    s.disks.push_back(d);
  }
  return s;
}

double cap_reaction_depth_slope(const std::vector<TimeseriesRow>& rows) {
  // Fig. 10 is the reaction against depth in the soil: a row whose tip is above the surface (a root
  // that grew out of the soil) has no soil to react, and its zero at a negative depth would make a
  // slope rise that no soil gave. Only rows with the tip below the surface count.
  std::vector<const TimeseriesRow*> in_soil;
  for (const auto& r : rows)
    if (r.t_sim_s > 0 && r.tip_depth_mm > 0) in_soil.push_back(&r);
  if (in_soil.size() < 5) return kNaN;
  double dmin = in_soil.front()->tip_depth_mm, dmax = dmin;
  for (const auto* r : in_soil) {
    dmin = std::min(dmin, r->tip_depth_mm);
    dmax = std::max(dmax, r->tip_depth_mm);
  }
  const double start = dmin + 0.25 * (dmax - dmin);
  std::vector<double> x, y;
  for (const auto* r : in_soil)
    if (r->tip_depth_mm >= start) {
      x.push_back(r->tip_depth_mm);
      y.push_back(r->cap_reaction_N);
    }
  if (x.size() < 5) return kNaN;
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  return c1;
}

double cap_reaction_mean(const std::vector<TimeseriesRow>& rows) {
  double sum = 0, span = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double dt = rows[k].t_sim_s - rows[k - 1].t_sim_s;
    if (!(dt > 0)) continue;
    sum += rows[k].cap_reaction_N * dt;
    span += dt;
  }
  return span > 0 ? sum / span : kNaN;
}

}  // namespace rootdem::workflow
