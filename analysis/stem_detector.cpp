#include "analysis/stem_detector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>


namespace rootdem::analysis {

namespace {

// Within this many pixels of the image's edge a pixel touches the border (object_filter.cpp's band).
constexpr int kBorderPx = 3;

// An object's pixels in rings of equal geodesic (8-connected, unit step) distance from a start
// pixel: ring g holds order[start[g] .. start[g + 1]).
struct Rings {
  std::vector<cv::Point> order;
  std::vector<int> start;
  int count() const { return static_cast<int>(start.size()) - 1; }
};

// `seen` (CV_8UC1, the labels' size) must be zero on entry and is zero again on return.
Rings rings_from(const cv::Mat& labels, int label, cv::Point seed, cv::Mat& seen) {
  Rings r;
  r.order.push_back(seed);
  seen.at<unsigned char>(seed) = 1;
  r.start.push_back(0);
  std::size_t ring_begin = 0;
  while (ring_begin < r.order.size()) {
    const std::size_t ring_end = r.order.size();
    r.start.push_back(static_cast<int>(ring_end));
    for (std::size_t k = ring_begin; k < ring_end; ++k) {
      const cv::Point p = r.order[k];
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const cv::Point q(p.x + dx, p.y + dy);
          if (q.x < 0 || q.y < 0 || q.x >= labels.cols || q.y >= labels.rows) continue;
          if (labels.at<int>(q) != label || seen.at<unsigned char>(q)) continue;
          seen.at<unsigned char>(q) = 1;
          r.order.push_back(q);
        }
    }
    ring_begin = ring_end;
  }
  // The loop pushed one boundary past the last ring: start has count() + 1 entries.
  for (const cv::Point& p : r.order) seen.at<unsigned char>(p) = 0;
  return r;
}

// The object (8-connected mask pixels) holding `seed`: marks its pixels `id` in `ids` and returns
// its bounding box and topmost pixel (of several, the one deepest inside the object).
struct Object {
  cv::Rect box;
  cv::Point top;
  int border_px = 0;  // pixels within kBorderPx of the image's edge
};

Object flood_object(const cv::Mat& mask, const cv::Mat& distance, cv::Mat& ids, int id, cv::Point seed) {
  std::vector<cv::Point> queue{seed};
  ids.at<int>(seed) = id;
  int x0 = seed.x, x1 = seed.x, y0 = seed.y, y1 = seed.y, border = 0;
  cv::Point top = seed;
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const cv::Point p = queue[k];
    border += p.x < kBorderPx || p.y < kBorderPx || p.x >= mask.cols - kBorderPx || p.y >= mask.rows - kBorderPx;
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    if (p.y < top.y || (p.y == top.y && distance.at<float>(p) > distance.at<float>(top))) top = p;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const cv::Point q(p.x + dx, p.y + dy);
        if (q.x < 0 || q.y < 0 || q.x >= mask.cols || q.y >= mask.rows) continue;
        if (!mask.at<unsigned char>(q) || ids.at<int>(q)) continue;
        ids.at<int>(q) = id;
        queue.push_back(q);
      }
  }
  return {cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1), top, border};
}

}  // namespace

cv::Mat find_cut_stems(const cv::Mat& mask, const cv::Mat& distance, double typical_radius_px, const StemOptions& o,
                       int* count) {
  CV_Assert(mask.type() == CV_8UC1 && distance.type() == CV_32FC1 && distance.size() == mask.size());
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8UC1);
  int found = 0;
  if (count) *count = 0;
  if (!(typical_radius_px > 0)) return out;
  // Only objects with a pixel as thick as a stem can be are walked (most photos have none).
  const double thick_enough = o.thickness_ratio * typical_radius_px;
  double peak = 0;
  cv::minMaxLoc(distance, nullptr, &peak, nullptr, nullptr, mask);
  if (peak < thick_enough) return out;
  std::vector<cv::Point> thick_pixels;
  cv::findNonZero((distance >= thick_enough) & mask, thick_pixels);
  cv::Mat labels = cv::Mat::zeros(mask.size(), CV_32S);
  cv::Mat seen = cv::Mat::zeros(mask.size(), CV_8UC1);
  int i = 0;
  for (const cv::Point& seed : thick_pixels) {
    if (labels.at<int>(seed)) continue;
    const Object object = flood_object(mask, distance, labels, ++i, seed);
    const cv::Rect& box = object.box;
    // What runs along the image's border is a frame, a tray's bar or a scan's edge (the object
    // filter's border rule: contact along more than half the long side), and a "stem" that runs
    // off the image's top may be anything; a root reaching the edge does not disqualify a crown.
    const cv::Point top = object.top;
    if (object.border_px > 0.5 * std::max(box.width, box.height) || top.y < kBorderPx) continue;
    const Rings rings = rings_from(labels, i, top, seen);
    const int levels = rings.count();
    std::vector<float> radius(static_cast<std::size_t>(levels), 0.0f);
    for (int g = 0; g < levels; ++g)
      for (int k = rings.start[static_cast<std::size_t>(g)]; k < rings.start[static_cast<std::size_t>(g) + 1]; ++k)
        radius[static_cast<std::size_t>(g)] = std::max(radius[static_cast<std::size_t>(g)], distance.at<float>(rings.order[static_cast<std::size_t>(k)]));
    // The stem starts at the first ring as thick as a stem can be, near the top (what is above it
    // is the cut end's ragged rim, or what the colour rules left of a green tip).
    const int search = std::min(levels, static_cast<int>(std::ceil(o.start_search_radii * thick_enough)) + 1);
    int first = -1;
    for (int g = 0; g < search && first < 0; ++g)
      if (radius[static_cast<std::size_t>(g)] >= thick_enough) first = g;
    if (first < 0) continue;
    // The stem's scale: the largest radius until the walk is one diameter past its start.
    int cap = -1;
    double scale = 0;
    for (int g = first; g < levels; ++g) {
      scale = std::max(scale, static_cast<double>(radius[static_cast<std::size_t>(g)]));
      if (g - first >= 2.0 * scale) {
        cap = g;
        break;
      }
    }
    if (cap < 0) continue;
    const double thick = o.min_radius_factor * scale;
    auto ring_is_stem = [&](int g) {
      const double r = radius[static_cast<std::size_t>(g)];
      if (r < thick || r > o.max_radius_factor * scale) return false;
      int x0 = mask.cols, y0 = mask.rows, x1 = -1, y1 = -1;
      for (int k = rings.start[static_cast<std::size_t>(g)]; k < rings.start[static_cast<std::size_t>(g) + 1]; ++k) {
        const cv::Point p = rings.order[static_cast<std::size_t>(k)];
        if (distance.at<float>(p) < thick) continue;
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
      }
      return std::hypot(x1 - x0 + 1, y1 - y0 + 1) <= o.max_thick_extent_radii * scale;
    };
    // The stem ends at the first ring of a run of non-stem rings longer than one radius; an object
    // that is stem to its end has no crown (a thick root alone) and is left.
    int end = -1, first_bad = -1;
    for (int g = cap; g < levels; ++g) {
      if (ring_is_stem(g)) {
        first_bad = -1;
        continue;
      }
      if (first_bad < 0) first_bad = g;
      if (g - first_bad + 1 > scale) {
        end = first_bad;
        break;
      }
    }
    if (end < 0) continue;
    // The stem's radius is the median of its rings'; it must be thick and a ribbon, longer than
    // a seed can be (seed_detector.hpp: at most three widths long).
    std::vector<float> along(radius.begin() + first, radius.begin() + end);
    std::nth_element(along.begin(), along.begin() + static_cast<std::ptrdiff_t>(along.size() / 2), along.end());
    const double stem_radius = along[along.size() / 2];
    if (stem_radius < thick_enough || end - first < o.min_length_radii * stem_radius) continue;
    // The stem's body: its thick core before the crown - the part of it joined to the stem's first
    // rings, not thick parts of the crown that the rings reach along thin roots - grown back to
    // the stem's outline, within the object and not past the crown's first ring by more than a
    // radius.
    // Worked in the object's box with room for the growth, not the whole image.
    const int grow = 2 * (static_cast<int>(std::ceil(thick)) + 1) + 1;
    const cv::Rect window = cv::Rect(box.x - grow, box.y - grow, box.width + 2 * grow, box.height + 2 * grow) &
                            cv::Rect(0, 0, mask.cols, mask.rows);
    auto at = [&](cv::Point p) { return p - window.tl(); };
    cv::Mat core = cv::Mat::zeros(window.size(), CV_8UC1);
    for (int k = 0; k < rings.start[static_cast<std::size_t>(end)]; ++k) {
      const cv::Point p = rings.order[static_cast<std::size_t>(k)];
      if (distance.at<float>(p) >= thick) core.at<unsigned char>(at(p)) = 255;
    }
    cv::Mat core_parts;
    cv::connectedComponents(core, core_parts, 8, CV_32S);
    std::vector<int> stem_parts;
    for (int k = rings.start[static_cast<std::size_t>(first)]; k < rings.start[static_cast<std::size_t>(cap) + 1]; ++k) {
      const int part = core_parts.at<int>(at(rings.order[static_cast<std::size_t>(k)]));
      if (part > 0 && std::find(stem_parts.begin(), stem_parts.end(), part) == stem_parts.end()) stem_parts.push_back(part);
    }
    for (int y = 0; y < core.rows; ++y) {
      const int* part = core_parts.ptr<int>(y);
      auto* c = core.ptr<unsigned char>(y);
      for (int x = 0; x < core.cols; ++x)
        if (c[x] && std::find(stem_parts.begin(), stem_parts.end(), part[x]) == stem_parts.end()) c[x] = 0;
    }
    // A core pixel is within (radius - thick) of the stem's medial line, whose outline lies a
    // radius away: the outline is within `thick` of the core.
    cv::dilate(core, core, cv::getStructuringElement(cv::MORPH_ELLIPSE, {grow, grow}));
    const int reach = rings.start[static_cast<std::size_t>(std::min(levels, end + static_cast<int>(std::ceil(scale))))];
    for (int k = 0; k < reach; ++k) {
      const cv::Point p = rings.order[static_cast<std::size_t>(k)];
      if (core.at<unsigned char>(at(p))) out.at<unsigned char>(p) = 255;
    }
    ++found;
  }
  if (count) *count = found;
  return out;
}

}  // namespace rootdem::analysis
