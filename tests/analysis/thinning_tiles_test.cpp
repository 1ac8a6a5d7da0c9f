// The thinning tiles: every component pixel written by exactly one tile, each read with its halo
// around it, the result equal to thinning the whole image, and the halo needed (the control: the
// same tiles without their halos give another skeleton).
#include <gtest/gtest.h>

#include <map>
#include <opencv2/imgproc.hpp>
#include <tuple>
#include <opencv2/ximgproc.hpp>

#include "analysis/skeleton_metrics.hpp"
#include "analysis/thinning_tiles.hpp"

namespace rootdem::analysis {
namespace {

// Wandering thick and thin strokes, some touching the image border, as one or more components,
// at most `widest` px wide.
cv::Mat strokes(int seed, int widest = 13) {
  cv::Mat m = cv::Mat::zeros(601, 803, CV_8UC1);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  for (int i = 0; i < 12; ++i) {
    cv::Point p(rng.uniform(0, 803), rng.uniform(0, 601));
    const int width = rng.uniform(1, widest + 1);
    for (int k = 0; k < 30; ++k) {
      const cv::Point q = p + cv::Point(rng.uniform(-30, 31), rng.uniform(-30, 31));
      cv::line(m, p, q, 255, width);
      p = q;
    }
  }
  return m;
}

struct Planned {
  cv::Mat labels, stats;
  std::vector<ThinningTile> tiles;
  cv::Mat distance;
};

Planned plan(const cv::Mat& mask) {
  Planned p;
  cv::Mat centroids;
  const int n = cv::connectedComponentsWithStats(mask, p.labels, p.stats, centroids, 8, CV_32S);
  p.distance = distance_to_background(mask);
  p.tiles = plan_thinning_tiles(p.labels, p.stats, n, p.distance);
  return p;
}

cv::Mat whole_image_thinning(const cv::Mat& mask) {
  cv::Mat padded, thinned;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::ximgproc::thinning(padded, thinned, cv::ximgproc::THINNING_ZHANGSUEN);
  return thinned(cv::Rect(1, 1, mask.cols, mask.rows)).clone();
}

cv::Rect component_box(const Planned& p, int label) {
  return {p.stats.at<int>(label, cv::CC_STAT_LEFT), p.stats.at<int>(label, cv::CC_STAT_TOP),
          p.stats.at<int>(label, cv::CC_STAT_WIDTH), p.stats.at<int>(label, cv::CC_STAT_HEIGHT)};
}

struct Coverage {
  int unwritten = 0, written_twice = 0, short_halo = 0;
};

// How `tiles` cover the mask: component pixels no tile writes or two tiles write, and written
// pixels read without their own 32 px grid cell's halo around them (within the component's box).
Coverage coverage(const cv::Mat& mask, const Planned& p, const std::vector<ThinningTile>& tiles) {
  Coverage c;
  cv::Mat writers = cv::Mat::zeros(mask.size(), CV_32S);
  std::map<std::tuple<int, int, int>, int> cell_halo;  // (label, cell x, cell y) -> halo
  for (const ThinningTile& t : tiles) {
    const cv::Rect box = component_box(p, t.label);
    const bool one_tile = box.width <= 64 && box.height <= 64;
    for (int y = t.interior.y; y < t.interior.y + t.interior.height; ++y)
      for (int x = t.interior.x; x < t.interior.x + t.interior.width; ++x) {
        if (p.labels.at<int>(y, x) != t.label) continue;
        ++writers.at<int>(y, x);
        if (one_tile) {
          c.short_halo += t.context != box;
          continue;
        }
        const int cx = (x - box.x) / 32, cy = (y - box.y) / 32;
        auto [it, fresh] = cell_halo.try_emplace({t.label, cx, cy}, 0);
        if (fresh) it->second = halo_px(p.distance, cv::Rect(box.x + 32 * cx, box.y + 32 * cy, 32, 32) & box);
        const int h = it->second;
        const cv::Rect needed = cv::Rect(x - h, y - h, 2 * h + 1, 2 * h + 1) & box;
        c.short_halo += (t.context & needed) != needed;
      }
  }
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      if (!mask.at<unsigned char>(y, x)) continue;
      c.unwritten += writers.at<int>(y, x) == 0;
      c.written_twice += writers.at<int>(y, x) > 1;
    }
  return c;
}

TEST(ThinningTiles, EveryPixelIsWrittenByOneTileAndReadWithItsHalo) {
  for (int seed : {1, 2, 3}) {
    const cv::Mat mask = strokes(seed);
    const Planned p = plan(mask);
    for (const ThinningTile& t : p.tiles) ASSERT_TRUE((t.context & t.interior) == t.interior) << "a tile reads its interior";
    const Coverage c = coverage(mask, p, p.tiles);
    EXPECT_EQ(c.unwritten, 0) << "seed " << seed;
    EXPECT_EQ(c.written_twice, 0) << "seed " << seed;
    EXPECT_EQ(c.short_halo, 0) << "seed " << seed;
    // Controls: every context one pixel short at its top (where the box allows), and one tile
    // written twice, are both seen.
    std::vector<ThinningTile> short_top = p.tiles, doubled = p.tiles;
    for (ThinningTile& t : short_top)
      if (t.context.y < t.interior.y) t.context = cv::Rect(t.context.x, t.context.y + 1, t.context.width, t.context.height - 1);
    EXPECT_GT(coverage(mask, p, short_top).short_halo, 0) << "seed " << seed;
    doubled.push_back(doubled.front());
    EXPECT_GT(coverage(mask, p, doubled).written_twice, 0) << "seed " << seed;
  }
}

TEST(ThinningTiles, EqualWholeImageThinningAndNeedTheirHalos) {
  int halo_less_mismatches = 0;
  for (int seed : {1, 2, 3, 4}) {
    const cv::Mat mask = seed == 4 ? strokes(seed, 40) : strokes(seed);  // 4: strokes thicker than the radius search
    const Planned p = plan(mask);
    cv::Mat tiled = cv::Mat::zeros(mask.size(), CV_8UC1);
    thin_tiles(p.labels, p.tiles, cv::ximgproc::THINNING_ZHANGSUEN, tiled);
    EXPECT_EQ(cv::countNonZero(tiled != whole_image_thinning(mask)), 0) << "seed " << seed;
    // Control: the same tiles reading only their interiors.
    std::vector<ThinningTile> bare = p.tiles;
    for (ThinningTile& t : bare) t.context = t.interior;
    cv::Mat cut = cv::Mat::zeros(mask.size(), CV_8UC1);
    thin_tiles(p.labels, bare, cv::ximgproc::THINNING_ZHANGSUEN, cut);
    halo_less_mismatches += cv::countNonZero(cut != whole_image_thinning(mask));
  }
  EXPECT_GT(halo_less_mismatches, 0) << "control: tiles without halos must cut the skeleton";
}

// The tiles visit fewer pixels than the planner before them did: 32 px squares of each large
// component's box, each with its cell's halo, clipped to the box (what the shrinking and merging
// are for).
TEST(ThinningTiles, VisitFewerPixelsThanSquareTiles) {
  const cv::Mat mask = strokes(4);
  const Planned p = plan(mask);
  std::int64_t visited = 0;
  for (const ThinningTile& t : p.tiles) visited += t.context.area();
  std::int64_t squares = 0;
  for (int label = 1; label < p.stats.rows; ++label) {
    const cv::Rect box = component_box(p, label);
    if (box.width <= 64 && box.height <= 64) {
      squares += box.area();
      continue;
    }
    for (int y = box.y; y < box.y + box.height; y += 32)
      for (int x = box.x; x < box.x + box.width; x += 32) {
        const cv::Rect cell = cv::Rect(x, y, 32, 32) & box;
        if (cv::countNonZero(p.labels(cell) == label) == 0) continue;
        const int h = halo_px(p.distance, cell);
        squares += (cv::Rect(cell.x - h, cell.y - h, cell.width + 2 * h, cell.height + 2 * h) & box).area();
      }
  }
  EXPECT_LT(visited, squares);
}

}  // namespace
}  // namespace rootdem::analysis
