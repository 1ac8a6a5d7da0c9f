#include "analysis/skeleton.hpp"

#include "analysis/components.hpp"
#include "analysis/pixel_neighbours.hpp"
#include "analysis/skeleton_metrics.hpp"
#include "analysis/thinning_tiles.hpp"

#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <vector>

namespace rootdem::analysis {

const char* to_string(ThinningMethod m) { return m == ThinningMethod::guo_hall ? "guo-hall" : "zhang-suen"; }

int crossing_number(const cv::Mat& s, int x, int y) {
  int transitions = 0;
  for (int i = 0; i < 8; ++i) {
    const bool a = is_set(s, x + kRingDx[static_cast<std::size_t>(i)], y + kRingDy[static_cast<std::size_t>(i)]);
    const bool b = is_set(s, x + kRingDx[static_cast<std::size_t>((i + 1) % 8)],
                          y + kRingDy[static_cast<std::size_t>((i + 1) % 8)]);
    transitions += !a && b;
  }
  return transitions;
}

cv::Mat thin(const cv::Mat& mask, ThinningMethod method, const cv::Mat& distance_in) {
  CV_Assert(mask.type() == CV_8UC1);
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8UC1);
  cv::Mat labels, stats, centroids;
  const int n = components_with_stats(mask != 0, labels, stats, centroids);
  if (n <= 1) return out;
  const cv::Mat distance = distance_in.empty() ? distance_to_background(mask) : distance_in;
  const int type = method == ThinningMethod::guo_hall ? cv::ximgproc::THINNING_GUOHALL : cv::ximgproc::THINNING_ZHANGSUEN;
  thin_tiles(labels, plan_thinning_tiles(labels, stats, n, distance), type, out);
  return out;
}

namespace {

// Walks from a tip along the skeleton. Returns the pixels passed (tip first, junction excluded),
// their length in px, and whether a junction ended the walk; stops early past `limit`.
struct Walk {
  std::vector<cv::Point> pixels;
  double length = 0.0;
  bool reached_junction = false;
  cv::Point junction;
};

Walk walk_from_tip(const cv::Mat& s, cv::Point tip, double limit) {
  Walk w;
  std::vector<cv::Point> visited{tip};
  auto seen = [&](cv::Point p) {
    for (const cv::Point& v : visited)
      if (v == p) return true;
    return false;
  };
  cv::Point cur = tip;
  w.pixels.push_back(tip);
  while (w.length <= limit) {
    std::vector<cv::Point> next;
    for (int i = 0; i < 8; ++i) {
      const cv::Point p(cur.x + kRingDx[static_cast<std::size_t>(i)], cur.y + kRingDy[static_cast<std::size_t>(i)]);
      if (is_set(s, p.x, p.y) && !seen(p)) next.push_back(p);
    }
    if (next.empty()) return w;  // the branch ends in another tip: not a spur
    // Of several unvisited neighbours (a staircase corner), continue from the one that leads on.
    cv::Point step = next.front();
    int best = -1;
    for (const cv::Point& c : next) {
      int ahead = 0;
      for (int i = 0; i < 8; ++i) {
        const cv::Point p(c.x + kRingDx[static_cast<std::size_t>(i)], c.y + kRingDy[static_cast<std::size_t>(i)]);
        if (is_set(s, p.x, p.y) && !seen(p) && p != c) ++ahead;
      }
      if (ahead > best) best = ahead, step = c;
    }
    if (crossing_number(s, step.x, step.y) >= 3) {
      w.reached_junction = true;
      w.junction = step;
      w.length += std::hypot(step.x - cur.x, step.y - cur.y);
      for (const cv::Point& c : next)
        if (c != step) w.pixels.push_back(c);  // corner pixels beside the junction go with the spur
      return w;
    }
    for (const cv::Point& c : next) {
      visited.push_back(c);
      if (c != step) w.pixels.push_back(c);
    }
    w.length += std::hypot(step.x - cur.x, step.y - cur.y);
    w.pixels.push_back(step);
    cur = step;
  }
  return w;
}

}  // namespace

namespace {

// Yokoi's connectivity number for 8-connected foreground (Yokoi, Toriwaki & Fukumura 1975):
// the pixel is simple - deleting it changes no connectivity - exactly when this is 1.
int yokoi_8(const cv::Mat& s, int x, int y) {
  // x1..x8 = E, NE, N, NW, W, SW, S, SE; c = 1 - x.
  static constexpr std::array<int, 8> dx{1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr std::array<int, 8> dy{0, -1, -1, -1, 0, 1, 1, 1};
  std::array<int, 9> c{};
  for (std::size_t k = 0; k < 8; ++k) c[k] = is_set(s, x + dx[k], y + dy[k]) ? 0 : 1;
  c[8] = c[0];
  int n = 0;
  for (std::size_t k = 0; k < 8; k += 2) n += c[k] - c[k] * c[k + 1] * c[(k + 2) % 8];
  return n;
}

}  // namespace

void remove_staircase_corners(cv::Mat& s) {
  for (int y = 0; y < s.rows; ++y) {
    auto* row = s.ptr<unsigned char>(y);
    for (int x = 0; x < s.cols; ++x) {
      if (!row[x]) continue;
      const bool n = is_set(s, x, y - 1), e = is_set(s, x + 1, y), so = is_set(s, x, y + 1), w = is_set(s, x - 1, y);
      if (!((n && e) || (e && so) || (so && w) || (w && n))) continue;
      int neighbours = 0;
      for (int i = 0; i < 8; ++i)
        neighbours += is_set(s, x + kRingDx[static_cast<std::size_t>(i)], y + kRingDy[static_cast<std::size_t>(i)]);
      // A simple pixel that is not a tip: removing it neither cuts the line nor shortens it.
      if (neighbours >= 2 && yokoi_8(s, x, y) == 1) row[x] = 0;
    }
  }
}

cv::Mat skeletonize(const cv::Mat& mask, ThinningMethod method, const cv::Mat& distance, double spur_extra_px) {
  cv::Mat s = thin(mask, method, distance);
  remove_staircase_corners(s);
  return prune_spurs(s, distance, spur_extra_px);
}

cv::Mat prune_spurs(const cv::Mat& skeleton, const cv::Mat& distance, double extra_px, int passes) {
  cv::Mat s = skeleton.clone();
  // No spur can be longer than the widest radius plus extra_px, which bounds every walk.
  double max_radius = 1.0;
  if (!distance.empty()) cv::minMaxLoc(distance, nullptr, &max_radius);
  const double limit = max_radius + extra_px;
  for (int pass = 0; pass < passes; ++pass) {
    std::vector<cv::Point> points;
    cv::findNonZero(s, points);
    std::vector<cv::Point> tips;
    for (const cv::Point& p : points)
      if (crossing_number(s, p.x, p.y) == 1) tips.push_back(p);
    std::vector<std::vector<cv::Point>> spurs;
    for (const cv::Point& tip : tips) {
      Walk w = walk_from_tip(s, tip, limit);
      if (!w.reached_junction) continue;
      const double radius = distance.empty() ? 1.0 : static_cast<double>(distance.at<float>(w.junction));
      if (w.length < radius + extra_px) spurs.push_back(std::move(w.pixels));
    }
    if (spurs.empty()) break;
    for (const auto& spur : spurs)
      for (const cv::Point& p : spur) s.at<unsigned char>(p) = 0;
  }
  return s;
}

}  // namespace rootdem::analysis
