#include "render/force_view.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "render/photo_palette.hpp"

namespace rootdem::render {

namespace {

// Grains are dark so that the colour map's whole range, not only its bright end, stands out;
// deeper layers slightly lighter so an interface stays visible.
constexpr float kSoilGreyByLayer[4] = {0.17f, 0.22f, 0.26f, 0.30f};

// Contact point on wall w of a disk centred at (x, y) mm: the centre's projection on the wall.
void wall_point(const Snapshot& s, std::uint32_t wall, double x, double y, double& wx, double& wy) {
  wx = x;
  wy = y;
  switch (wall) {
    case 0: wx = 0; break;
    case 1: wx = s.box_width_mm; break;
    case 2: wy = 0; break;
    default: wy = s.box_height_mm; break;
  }
}

}  // namespace

void validate(const ForceViewOptions& o) {
  if (!std::isfinite(o.force_scale_N) || !(o.force_scale_N > 0) || o.force_scale_N > kMaxForceScaleN) {
    std::ostringstream msg;
    msg << "force scale " << o.force_scale_N << " N, allowed (0, " << kMaxForceScaleN << "] N";
    throw InputError(msg.str());
  }
  if (!std::isfinite(o.max_width_mm) || !(o.max_width_mm > 0) || o.max_width_mm > 10) {
    std::ostringstream msg;
    msg << "force line width " << o.max_width_mm << " mm, allowed (0, 10] mm";
    throw InputError(msg.str());
  }
}

double segment_width_px(double normal_N, const ForceViewOptions& o, const ImageGeometry& g) {
  if (!(normal_N > 0)) return 0;
  return g.length_px(o.max_width_mm) * std::min(1.0, normal_N / o.force_scale_N);
}

void build_force_segments(const Snapshot& s, const ImageGeometry& g, const ForceViewOptions& o,
                          std::vector<SegmentInstance>& out) {
  validate(o);
  out.clear();
  // (force, contact) pairs sorted weakest first, ties in snapshot order, so the picture does not
  // depend on the sort; contiguous keys sort several times faster than indices into the contacts.
  thread_local std::vector<std::pair<float, std::uint32_t>> order;
  order.clear();
  order.reserve(s.contacts.size());
  const std::size_t n = s.disks.size();
  // A segment whose ink is below half a grey level in every pixel cannot change an 8-bit image.
  const double invisible_N = o.force_scale_N * (0.5 / 255.0) / std::max(1e-12, g.length_px(o.max_width_mm));
  for (std::uint32_t k = 0; k < s.contacts.size(); ++k) {
    const SnapshotContact& c = s.contacts[k];
    const bool wall = c.kind == ContactKind::Wall;
    if (c.a >= n || (wall ? c.b >= 4 : c.b >= n))
      throw InputError("snapshot contact " + std::to_string(k) + " between elements " + std::to_string(c.a) + " and " +
                       std::to_string(c.b) + ", allowed indices below " + std::to_string(n) + " (walls 0-3)");
    if (wall && !o.wall_contacts) continue;
    if (c.normal_N > invisible_N) order.emplace_back(c.normal_N, k);
  }
  std::sort(order.begin(), order.end());
  out.reserve(order.size());
  for (const auto& [force, k] : order) {
    const SnapshotContact& c = s.contacts[k];
    const SnapshotDisk& a = s.disks[c.a];
    double bx, by;
    if (c.kind == ContactKind::Wall) {
      wall_point(s, c.b, a.x_mm, a.y_mm, bx, by);
    } else {
      bx = s.disks[c.b].x_mm;
      by = s.disks[c.b].y_mm;
    }
    const double width = segment_width_px(force, o, g);
    const double fraction = std::min(1.0, double(force) / o.force_scale_N);
    const Rgb8 colour = colour_at(o.colour_map, fraction);
    // A hairline keeps one pixel of width and gives up opacity instead.
    const double half = std::max(0.5, 0.5 * width);
    const double alpha = std::min(1.0, width);
    SegmentInstance seg{static_cast<float>(g.x_px(a.x_mm)), static_cast<float>(g.y_px(a.y_mm)),
                        static_cast<float>(g.x_px(bx)),     static_cast<float>(g.y_px(by)),
                        static_cast<float>(half),           {colour.r, colour.g, colour.b, unit_to_byte(float(alpha))}};
    out.push_back(seg);
  }
}

void build_force_disks(const Snapshot& s, const ImageGeometry& g, bool root, std::vector<DiskInstance>& out) {
  out.clear();
  for (std::size_t i = 0; i < s.disks.size(); ++i) {
    const SnapshotDisk& d = s.disks[i];
    if ((d.kind == DiskKind::Root) != root) continue;
    if (!std::isfinite(d.x_mm) || !std::isfinite(d.y_mm) || !std::isfinite(d.radius_mm) || !(d.radius_mm > 0))
      throw InputError("snapshot disk " + std::to_string(i) + " with a non-finite centre or a radius that is not > 0");
    DiskTint tint;
    if (root) {
      tint = {unit_to_byte(kRootColour.r), unit_to_byte(kRootColour.g), unit_to_byte(kRootColour.b), 0};
    } else {
      const std::uint8_t v = unit_to_byte(kSoilGreyByLayer[std::min<std::size_t>(d.layer, 3)]);
      tint = {v, v, v, 0};
    }
    out.push_back({static_cast<float>(g.x_px(d.x_mm)), static_cast<float>(g.y_px(d.y_mm)),
                   static_cast<float>(g.length_px(d.radius_mm)), tint});
  }
}

double force_scale_for(std::vector<float> f) {
  f.erase(std::remove_if(f.begin(), f.end(), [](float v) { return !(v > 0) || !std::isfinite(v); }), f.end());
  if (f.empty()) return 1.0;
  // The ⌈0.99·n⌉-th smallest, in integers (0.99·100 is 99.00000000000001 in doubles).
  const std::size_t k = std::min(f.size() - 1, (99 * f.size() + 99) / 100 - 1);
  std::nth_element(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(k), f.end());
  const double p99 = f[k];
  const double decade = std::pow(10.0, std::floor(std::log10(p99)));
  // Forces are floats: 0.2f (0.2000000030) still gets the scale 0.2.
  for (double step : {1.0, 2.0, 5.0, 10.0})
    if (step * decade >= p99 * (1 - 1e-6)) return std::min(kMaxForceScaleN, step * decade);
  return std::min(kMaxForceScaleN, 10 * decade);
}

double force_scale_for(const std::vector<Snapshot>& snapshots) {
  std::vector<float> forces;
  for (const auto& s : snapshots)
    for (const auto& c : s.contacts) forces.push_back(c.normal_N);
  return force_scale_for(std::move(forces));
}

}  // namespace rootdem::render
