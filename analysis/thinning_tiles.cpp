#include "analysis/thinning_tiles.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <vector>

namespace rootdem::analysis {

namespace {

constexpr int kTile = 32;
// The radius that sets an interior's halo is looked up this far around it.
constexpr int kRadiusSearch = 24;

cv::Rect grown(const cv::Rect& r, int by) { return {r.x - by, r.y - by, r.width + 2 * by, r.height + 2 * by}; }

struct Piece {
  cv::Rect interior;
  int halo = 0;
  std::int64_t cost = 0;  // pixels the thinning visits: the context's area
};

struct Cell {
  cv::Rect pixels;  // bounding box of the component's pixels in the grid cell (empty: none)
  int halo = 0;     // the grid cell's halo
};

struct Planner {
  cv::Rect box;  // the component's bounding box

  Piece piece(const cv::Rect& interior, int halo) const {
    return {interior, halo, static_cast<std::int64_t>((grown(interior, halo) & box).area())};
  }

  // Merges consecutive cells of one column (or row) while one rectangle costs no more than two.
  // A merged piece takes the largest halo of its cells, so every pixel keeps at least its own.
  void merge_line(const std::vector<Cell>& cells, std::vector<Piece>& out) const {
    bool open = false;
    Piece run;
    for (const Cell& cell : cells) {
      if (cell.pixels.empty()) continue;
      const Piece next = piece(cell.pixels, cell.halo);
      if (open) {
        const Piece merged = piece(run.interior | cell.pixels, std::max(run.halo, cell.halo));
        if (merged.cost <= run.cost + next.cost) {
          run = merged;
          continue;
        }
        out.push_back(run);
      }
      run = next;
      open = true;
    }
    if (open) out.push_back(run);
  }
};

std::int64_t total_cost(const std::vector<Piece>& pieces) {
  std::int64_t c = 0;
  for (const Piece& p : pieces) c += p.cost;
  return c;
}

}  // namespace

int halo_px(const cv::Mat& distance, const cv::Rect& interior) {
  const cv::Rect around = grown(interior, kRadiusSearch) & cv::Rect(0, 0, distance.cols, distance.rows);
  double radius = 0;
  cv::minMaxLoc(distance(around), nullptr, &radius);
  // Each thinning iteration (two sub-passes) carries information two pixels, and about radius + 2
  // iterations finish a root that thick.
  return 2 * (static_cast<int>(std::ceil(radius)) + 3);
}

std::vector<ThinningTile> plan_thinning_tiles(const cv::Mat& labels, const cv::Mat& stats, int n, const cv::Mat& distance) {
  std::vector<ThinningTile> tiles;
  for (int i = 1; i < n; ++i) {
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    if (box.width <= 2 * kTile && box.height <= 2 * kTile) {
      tiles.push_back({i, box, box});
      continue;
    }
    // The bounding box of the component's pixels in every grid cell.
    const int cols = (box.width + kTile - 1) / kTile, rows = (box.height + kTile - 1) / kTile;
    std::vector<int> x0(static_cast<std::size_t>(cols * rows), INT_MAX), y0(x0), x1(x0.size(), -1), y1(x1);
    for (int y = box.y; y < box.y + box.height; ++y) {
      const int* lab = labels.ptr<int>(y);
      const int cy = (y - box.y) / kTile;
      for (int x = box.x; x < box.x + box.width; ++x) {
        if (lab[x] != i) continue;
        const auto c = static_cast<std::size_t>(cy * cols + (x - box.x) / kTile);
        x0[c] = std::min(x0[c], x);
        x1[c] = std::max(x1[c], x);
        y0[c] = std::min(y0[c], y);
        y1[c] = std::max(y1[c], y);
      }
    }
    // The halo is the grid cell's (its radius searched around the whole cell), whatever the
    // cell's pixels: a pixel's halo does not depend on how the cells are merged.
    const cv::Rect image(0, 0, labels.cols, labels.rows);
    std::vector<Cell> cells(static_cast<std::size_t>(cols * rows));
    for (int cy = 0; cy < rows; ++cy)
      for (int cx = 0; cx < cols; ++cx) {
        const auto c = static_cast<std::size_t>(cy * cols + cx);
        if (x1[c] < 0) continue;
        const cv::Rect grid = cv::Rect(box.x + cx * kTile, box.y + cy * kTile, kTile, kTile) & box;
        cells[c] = {cv::Rect(x0[c], y0[c], x1[c] - x0[c] + 1, y1[c] - y0[c] + 1), halo_px(distance, grid & image)};
      }
    const Planner planner{box};
    std::vector<Piece> by_column, by_row;
    std::vector<Cell> line;
    for (int cx = 0; cx < cols; ++cx) {
      line.clear();
      for (int cy = 0; cy < rows; ++cy) line.push_back(cells[static_cast<std::size_t>(cy * cols + cx)]);
      planner.merge_line(line, by_column);
    }
    for (int cy = 0; cy < rows; ++cy) {
      line.clear();
      for (int cx = 0; cx < cols; ++cx) line.push_back(cells[static_cast<std::size_t>(cy * cols + cx)]);
      planner.merge_line(line, by_row);
    }
    const std::vector<Piece>& plan = total_cost(by_column) <= total_cost(by_row) ? by_column : by_row;
    for (const Piece& p : plan) tiles.push_back({i, p.interior, grown(p.interior, p.halo) & box});
  }
  return tiles;
}

void thin_tiles(const cv::Mat& labels, const std::vector<ThinningTile>& tiles, int type, cv::Mat& out) {
  cv::parallel_for_(cv::Range(0, static_cast<int>(tiles.size())), [&](const cv::Range& range) {
    for (int t = range.start; t < range.end; ++t) {
      const ThinningTile& tile = tiles[static_cast<std::size_t>(t)];
      // OpenCV 4.6 divides the input by 255, so the component must be exactly 0/255. Its thinning
      // never alters the outermost row and column: one pixel of padding.
      cv::Mat component = labels(tile.context) == tile.label;
      cv::Mat padded, thinned;
      cv::copyMakeBorder(component, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
      cv::ximgproc::thinning(padded, thinned, type);
      const cv::Point shift = tile.interior.tl() - tile.context.tl() + cv::Point(1, 1);
      // Interiors of one component are disjoint and a tile sets only its own component's pixels:
      // no two tiles write the same pixel.
      for (int y = 0; y < tile.interior.height; ++y) {
        const auto* src = thinned.ptr<unsigned char>(y + shift.y) + shift.x;
        const int* lab = labels.ptr<int>(tile.interior.y + y) + tile.interior.x;
        auto* dst = out.ptr<unsigned char>(tile.interior.y + y) + tile.interior.x;
        for (int x = 0; x < tile.interior.width; ++x)
          if (src[x] && lab[x] == tile.label) dst[x] = 255;
      }
    }
  });
}

}  // namespace rootdem::analysis
