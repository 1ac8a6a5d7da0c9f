#include "analysis/root_architecture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <queue>

#include "analysis/skeleton_metrics.hpp"

namespace rootdem::analysis {

double chain_length_px(const std::vector<cv::Point>& chain) {
  // Kimura's estimator assumes one direction (a straight or gently curving line): over a bent
  // chain its single mix of link counts undercuts (a right-angled elbow of 100 diagonal and 100
  // straight links gives 230 px for 241). It is applied to pieces of 16 links and summed.
  constexpr std::size_t kPiece = 16;
  double length = 0;
  long orthogonal = 0, diagonal = 0;
  for (std::size_t i = 1; i < chain.size(); ++i) {
    const cv::Point d = chain[i] - chain[i - 1];
    if (d.x != 0 && d.y != 0) {
      ++diagonal;
    } else if (d.x != 0 || d.y != 0) {
      ++orthogonal;
    }
    if (i % kPiece == 0) {
      length += kimura_length(orthogonal, diagonal);
      orthogonal = diagonal = 0;
    }
  }
  return length + kimura_length(orthogonal, diagonal);
}

PathShape path_shape(const RootPath& path) {
  PathShape s;
  if (path.pixels.size() < 2) return s;
  const cv::Point2d base = path.pixels.front(), tip = path.pixels.back();
  const double chord = cv::norm(tip - base);
  s.tortuosity = chord > 0 ? std::max(1.0, path.length_px / chord) : 1.0;
  // Walk back from the tip over the last tenth of the length (at least 10 px).
  const double reach = std::max(10.0, 0.1 * path.length_px);
  double walked = 0;
  std::size_t i = path.pixels.size() - 1;
  while (i > 0 && walked < reach) {
    walked += cv::norm(cv::Point2d(path.pixels[i] - path.pixels[i - 1]));
    --i;
  }
  const cv::Point2d d = tip - cv::Point2d(path.pixels[i]);
  if (cv::norm(d) > 0) s.tip_angle_deg = std::atan2(d.x, d.y) * 180.0 / CV_PI;
  return s;
}

namespace {

constexpr int kStepDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kStepDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

struct Part {
  std::vector<cv::Point> pixels;
};

}  // namespace

RootArchitecture decompose_skeleton(const cv::Mat& skeleton, const ArchitectureOptions& o) {
  RootArchitecture arch;
  cv::Mat labels;
  const int n = cv::connectedComponents(skeleton != 0, labels, 8, CV_32S);
  if (n <= 1) return arch;
  std::vector<Part> parts(static_cast<std::size_t>(n));
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    for (int x = 0; x < labels.cols; ++x)
      if (l[x]) parts[static_cast<std::size_t>(l[x])].pixels.emplace_back(x, y);
  }
  parts.erase(parts.begin());
  std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.pixels.size() > b.pixels.size(); });
  // Local index of every skeleton pixel within its part.
  cv::Mat index(skeleton.size(), CV_32S, cv::Scalar(-1));
  int plant = 0;
  for (const Part& part : parts) {
    if (static_cast<double>(part.pixels.size()) < o.min_plant_length_px) break;
    const int count = static_cast<int>(part.pixels.size());
    for (int i = 0; i < count; ++i) index.at<int>(part.pixels[static_cast<std::size_t>(i)]) = i;
    // Base: the pixel nearest a seed within reach, else the topmost (then leftmost).
    int base = 0;
    double best_seed = o.seed_reach_px;
    bool at_seed = false;
    for (int i = 0; i < count; ++i) {
      const cv::Point p = part.pixels[static_cast<std::size_t>(i)];
      for (const cv::Point2d& seed : o.seeds) {
        const double d = cv::norm(cv::Point2d(p) - seed);
        if (d < best_seed) best_seed = d, base = i, at_seed = true;
      }
    }
    if (!at_seed)
      for (int i = 1; i < count; ++i) {
        const cv::Point p = part.pixels[static_cast<std::size_t>(i)], b = part.pixels[static_cast<std::size_t>(base)];
        if (p.y < b.y || (p.y == b.y && p.x < b.x)) base = i;
      }
    // Geodesic distances from the base (Dijkstra; steps of 1 and sqrt 2).
    std::vector<double> dist(static_cast<std::size_t>(count), std::numeric_limits<double>::infinity());
    std::vector<int> up(static_cast<std::size_t>(count), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    dist[static_cast<std::size_t>(base)] = 0;
    heap.emplace(0.0, base);
    while (!heap.empty()) {
      const auto [d, v] = heap.top();
      heap.pop();
      if (d > dist[static_cast<std::size_t>(v)]) continue;
      const cv::Point p = part.pixels[static_cast<std::size_t>(v)];
      for (int k = 0; k < 8; ++k) {
        const int x = p.x + kStepDx[k], y = p.y + kStepDy[k];
        if (x < 0 || y < 0 || x >= skeleton.cols || y >= skeleton.rows) continue;
        const int w = index.at<int>(y, x);
        if (w < 0) continue;
        const double nd = d + (k < 4 ? 1.0 : std::sqrt(2.0));
        if (nd < dist[static_cast<std::size_t>(w)]) {
          dist[static_cast<std::size_t>(w)] = nd;
          up[static_cast<std::size_t>(w)] = v;
          heap.emplace(nd, w);
        }
      }
    }
    // Farthest descendant of every node, and the child that leads to it.
    std::vector<int> order(static_cast<std::size_t>(count));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return dist[static_cast<std::size_t>(a)] > dist[static_cast<std::size_t>(b)]; });
    std::vector<double> reach(dist);
    std::vector<int> heir(static_cast<std::size_t>(count), -1);
    std::vector<std::vector<int>> children(static_cast<std::size_t>(count));
    for (int v : order) {
      const int u = up[static_cast<std::size_t>(v)];
      if (u < 0) continue;
      children[static_cast<std::size_t>(u)].push_back(v);
      if (heir[static_cast<std::size_t>(u)] < 0 || reach[static_cast<std::size_t>(v)] > reach[static_cast<std::size_t>(heir[static_cast<std::size_t>(u)])]) {
        heir[static_cast<std::size_t>(u)] = v;
        reach[static_cast<std::size_t>(u)] = std::max(reach[static_cast<std::size_t>(u)], reach[static_cast<std::size_t>(v)]);
      }
    }
    // Longest-path decomposition: follow the heir from each start; other children start roots.
    struct Start {
      int node, attach, parent, order;
    };
    std::vector<Start> stack{{base, -1, -1, 0}};
    const std::size_t first_root = arch.roots.size();
    while (!stack.empty()) {
      const Start s = stack.back();
      stack.pop_back();
      RootPath root;
      root.parent = s.parent;
      root.order = s.order;
      root.plant = plant;
      if (s.attach >= 0) root.pixels.push_back(part.pixels[static_cast<std::size_t>(s.attach)]);
      std::vector<int> chain;
      for (int v = s.node; v >= 0; v = heir[static_cast<std::size_t>(v)]) {
        chain.push_back(v);
        root.pixels.push_back(part.pixels[static_cast<std::size_t>(v)]);
      }
      root.length_px = chain_length_px(root.pixels);
      if (root.length_px < o.min_root_length_px && s.parent >= 0) continue;
      const int me = static_cast<int>(arch.roots.size());
      arch.roots.push_back(std::move(root));
      // Branches nearer the base are pushed last, so they are taken first.
      for (auto it = chain.rbegin(); it != chain.rend(); ++it)
        for (int c : children[static_cast<std::size_t>(*it)])
          if (c != heir[static_cast<std::size_t>(*it)]) stack.push_back({c, *it, me, s.order + 1});
    }
    if (arch.roots.size() > first_root) ++plant;
    for (const cv::Point& p : part.pixels) index.at<int>(p) = -1;
  }
  arch.plants = plant;
  return arch;
}

}  // namespace rootdem::analysis
