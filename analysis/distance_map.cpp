#include "analysis/distance_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/core/utility.hpp>
#include <vector>

namespace rootdem::analysis {

// Why not cv::distanceTransform(DIST_MASK_PRECISE): it runs its exact two-pass transform (Felzenszwalb
// & Huttenlocher 2012, Theory Comput. 8:415) over every pixel of the foreground's bounding box, which on
// a root photo is most of the image, in about 24 ms per 2048 x 2048 mask on one core. Here the column
// pass is two vectorisable sweeps, and the row pass visits only the foreground's runs: a foreground
// pixel's nearest background pixel in the row pass is never beyond the background pixels that end its
// run, so each run is solved on its own with those two as sentinels. Same algorithm, same values
// (tests/analysis/distance_map_test.cpp compares with OpenCV's), at a few milliseconds.

namespace {

// Columns per task of the column pass: a block's rows are contiguous and stay in cache.
constexpr int kColumnBlock = 256;

// Column pass: the vertical distance (px) to the nearest background pixel, written into `out`.
void vertical_distances(const cv::Mat& mask, cv::Mat& out, int x0, int x1) {
  const int w = x1 - x0;
  std::vector<float> run(static_cast<std::size_t>(w), 0.0f);
  for (int y = 0; y < mask.rows; ++y) {  // downwards: distance to the nearest background above
    const auto* m = mask.ptr<unsigned char>(y) + x0;
    float* o = out.ptr<float>(y) + x0;
    for (int i = 0; i < w; ++i) {
      run[i] = m[i] ? run[i] + 1.0f : 0.0f;
      o[i] = run[i];
    }
  }
  std::fill(run.begin(), run.end(), 0.0f);
  for (int y = mask.rows - 1; y >= 0; --y) {  // upwards: the nearer of below and above
    const auto* m = mask.ptr<unsigned char>(y) + x0;
    float* o = out.ptr<float>(y) + x0;
    for (int i = 0; i < w; ++i) {
      run[i] = m[i] ? run[i] + 1.0f : 0.0f;
      o[i] = std::min(o[i], run[i]);
    }
  }
}

// A boundary of the lower envelope of parabolas, the rational num / den (den > 0).
struct Boundary {
  std::int64_t num;
  std::int64_t den;
};

// Row pass over the run [a, b) of one row: `g` holds the vertical distances, replaced by the
// Euclidean ones. Sites a - 1 and b are background (height 0). Integer arithmetic throughout, so the
// envelope is exact.
void solve_run(float* g, int a, int b, std::vector<std::int64_t>& f, std::vector<int>& v, std::vector<Boundary>& z) {
  const int n = b - a + 2;  // sites a-1 .. b, index i is column a - 1 + i
  f.resize(static_cast<std::size_t>(n));
  v.resize(static_cast<std::size_t>(n));
  z.resize(static_cast<std::size_t>(n) + 1);
  f[0] = 0;
  f[static_cast<std::size_t>(n - 1)] = 0;
  for (int i = 1; i < n - 1; ++i) {
    const auto h = static_cast<std::int64_t>(g[a - 1 + i]);
    f[static_cast<std::size_t>(i)] = h * h;
  }
  // Parabola i meets parabola j > i at s = ((f_j + j^2) - (f_i + i^2)) / (2 (j - i)).
  auto meet = [&](int i, int j) {
    const std::int64_t ii = i, jj = j;
    return Boundary{(f[static_cast<std::size_t>(j)] + jj * jj) - (f[static_cast<std::size_t>(i)] + ii * ii), 2 * (jj - ii)};
  };
  auto at_or_before = [](const Boundary& s, const Boundary& t) { return s.num * t.den <= t.num * s.den; };
  int k = 0;
  v[0] = 0;
  z[0] = {-1, 0};  // minus infinity: never compared (k stays >= 0 below)
  for (int q = 1; q < n; ++q) {
    Boundary s = meet(v[static_cast<std::size_t>(k)], q);
    while (k > 0 && at_or_before(s, z[static_cast<std::size_t>(k)])) {
      --k;
      s = meet(v[static_cast<std::size_t>(k)], q);
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = s;
  }
  // Evaluate at the run's own pixels 1 .. n-2.
  int e = 0;
  for (int q = 1; q < n - 1; ++q) {
    while (e < k && z[static_cast<std::size_t>(e) + 1].num <= static_cast<std::int64_t>(q) * z[static_cast<std::size_t>(e) + 1].den) ++e;
    const int p = v[static_cast<std::size_t>(e)];
    const std::int64_t dq = q - p;
    g[a - 1 + q] = std::sqrt(static_cast<float>(dq * dq + f[static_cast<std::size_t>(p)]));
  }
}

void horizontal_distances(const cv::Mat& mask, cv::Mat& out, int y0, int y1) {
  std::vector<std::int64_t> f;
  std::vector<int> v;
  std::vector<Boundary> z;
  for (int y = y0; y < y1; ++y) {
    const auto* m = mask.ptr<unsigned char>(y);
    float* g = out.ptr<float>(y);
    for (int x = 0; x < mask.cols;) {
      if (!m[x]) {
        ++x;
        continue;
      }
      const int a = x;
      while (x < mask.cols && m[x]) ++x;
      solve_run(g, a, x, f, v, z);
    }
  }
}

}  // namespace

cv::Mat distance_to_background(const cv::Mat& any_mask) {
  // Any single-channel mask: nonzero is foreground.
  CV_Assert(any_mask.channels() == 1);
  const cv::Mat mask = any_mask.type() == CV_8UC1 ? any_mask : cv::Mat(any_mask != 0);
  // The vertical distances are whole numbers, exact in float below 2^24 px. The squared distance is
  // rounded to float before its root, as OpenCV does; it is exact below 2^24 (distances under 4,096 px).
  cv::Mat out(mask.size(), CV_32F);
  const int column_blocks = (mask.cols + kColumnBlock - 1) / kColumnBlock;
  cv::parallel_for_(cv::Range(0, column_blocks), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i)
      vertical_distances(mask, out, i * kColumnBlock, std::min(mask.cols, (i + 1) * kColumnBlock));
  });
  constexpr int kRowStrip = 64;
  const int strips = (mask.rows + kRowStrip - 1) / kRowStrip;
  cv::parallel_for_(cv::Range(0, strips), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i) horizontal_distances(mask, out, i * kRowStrip, std::min(mask.rows, (i + 1) * kRowStrip));
  });
  return out;
}

}  // namespace rootdem::analysis
