#include "sim/pair_list.hpp"

#include "sim/species.hpp"

#include <algorithm>
#include <cstdint>
#include <climits>
#include <omp.h>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace rootdem {

namespace {

// History of pair (i, j) in `old`, or 0 when it was not there.
inline double carried_shear(const PairList& old, std::uint32_t i, std::uint32_t j) {
  if (i + 1 >= old.offset.size()) return 0.0;
  for (std::uint32_t k = old.offset[i]; k < old.offset[i + 1]; ++k)
    if (old.partner[k] == j) return old.shear_N[k];
  return 0.0;
}

// The candidates of one stencil row, items [q0, q1) of the grid in its item order.
struct CandidateRows {
  const double* x;
  const double* y;
  const double* r;
  const std::uint32_t* index;
};

// Writes to `out` the candidates of [q0, q1) that are a higher index than i and within reach
// (centre distance below r_i + r_j + skin), in item order, and returns how many. Whether a
// candidate is kept is a coin toss the branch predictor loses (it cost most of a rebuild), so each
// is written and the count advanced by the test's outcome. The vector path makes the same tests
// in the same arithmetic (no contraction: CMakeLists.txt), four candidates at a time.
inline std::size_t keep_within_reach(std::uint32_t q0, std::uint32_t q1, const CandidateRows& c, std::uint32_t i,
                                     double xi, double yi, double ri, double skin, std::uint32_t* out) {
  std::size_t kept = 0;
  std::uint32_t q = q0;
#if defined(__AVX2__)
  const __m256d vx = _mm256_set1_pd(xi), vy = _mm256_set1_pd(yi), vr = _mm256_set1_pd(ri), vs = _mm256_set1_pd(skin);
  // Unsigned j > i as a signed comparison after flipping both sign bits.
  const __m128i flip = _mm_set1_epi32(INT32_MIN);
  const __m128i vi = _mm_xor_si128(_mm_set1_epi32(static_cast<int>(i)), flip);
  for (; q + 4 <= q1; q += 4) {
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(c.x + q), vx);
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(c.y + q), vy);
    const __m256d reach = _mm256_add_pd(_mm256_add_pd(vr, _mm256_loadu_pd(c.r + q)), vs);
    const __m256d near = _mm256_cmp_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                                       _mm256_mul_pd(reach, reach), _CMP_LT_OQ);
    const __m128i j = _mm_loadu_si128(reinterpret_cast<const __m128i*>(c.index + q));
    const __m128i higher = _mm_cmpgt_epi32(_mm_xor_si128(j, flip), vi);
    const int bits = _mm256_movemask_pd(near) & _mm_movemask_ps(_mm_castsi128_ps(higher));
    for (int l = 0; l < 4; ++l) {
      out[kept] = c.index[q + static_cast<std::uint32_t>(l)];
      kept += static_cast<std::size_t>((bits >> l) & 1);
    }
  }
#endif
  for (; q < q1; ++q) {
    const double dx = c.x[q] - xi, dy = c.y[q] - yi;
    const double reach = ri + c.r[q] + skin;
    out[kept] = c.index[q];
    kept += static_cast<std::size_t>((c.index[q] > i) & (dx * dx + dy * dy < reach * reach));
  }
  return kept;
}

}  // namespace

void finish_pair_list(PairList& list, std::size_t n, const ParticleProps& props, int threads) {
  const int nt = std::max(1, threads);
  list.lower.resize(list.partner.size());
  list.kind.resize(list.partner.size());
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      list.lower[k] = static_cast<std::uint32_t>(i);
      list.kind[k] = static_cast<std::uint32_t>(props.species[i]) * SpeciesTable::kMaxSpecies + props.species[list.partner[k]];
    }
  list.rev_offset.assign(n + 1, 0);
  for (auto j : list.partner) ++list.rev_offset[j + 1];
  for (std::size_t c = 0; c < n; ++c) list.rev_offset[c + 1] += list.rev_offset[c];
  list.rev_pair.resize(list.partner.size());
  std::vector<std::uint32_t> fill(list.rev_offset.begin(), list.rev_offset.end() - 1);
  // Pairs are visited in increasing k, so each element's reverse list is sorted: a fixed order.
  for (std::size_t k = 0; k < list.partner.size(); ++k)
    list.rev_pair[fill[list.partner[k]]++] = static_cast<std::uint32_t>(k);
  // One extra force record at the end stays zero: it pads the fixed-width rows.
  const std::uint32_t zero = static_cast<std::uint32_t>(list.partner.size());
  list.rev_rows.resize(n * PairList::kRevSlots);
  list.own_rows.resize(n * PairList::kOwnSlots);
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t owned = list.offset[i + 1] - list.offset[i];
    for (std::uint32_t q = 0; q < PairList::kOwnSlots; ++q)
      list.own_rows[i * PairList::kOwnSlots + q] = q < owned ? list.offset[i] + q : zero;
    const std::uint32_t upper = list.rev_offset[i + 1] - list.rev_offset[i];
    for (std::uint32_t q = 0; q < PairList::kRevSlots; ++q)
      list.rev_rows[i * PairList::kRevSlots + q] = q < upper ? list.rev_pair[list.rev_offset[i] + q] : zero;
  }
  // The kernel writes every record before any sum reads it (an awake element's pairs are all in
  // the pass), so only the pad record need be zero: zeroing the whole buffer each rebuild cost as
  // much as the rest of finishing the list. Grown buffers are value-initialised anyway.
  list.force.resize(PairList::kForceStride * (list.partner.size() + 1));
  std::fill(list.force.end() - PairList::kForceStride, list.force.end(), 0.0);
}

void build_pair_list(const ParticleState& s, const ParticleProps& p, const CellGrid& grid,
                     std::size_t count, double skin_m, const PairList& old, PairList& list, int threads,
                     PairListScratch* scratch) {
  const std::size_t n = count;
  PairListScratch local;
  PairListScratch& w = scratch != nullptr ? *scratch : local;
  // One chunk of elements per thread the region actually gets (OMP_THREAD_LIMIT, OMP_DYNAMIC or a
  // nested region may give fewer than asked for), concatenated in order afterwards.
  const auto& cell = grid.particle_cell();
  const auto& items = grid.items();
  const double* x = s.x.data();
  const double* y = s.y.data();
  const double* r = p.radius_m.data();
  // The candidates' positions and radii in the grid's item order, so that a stencil row (whose
  // cells are consecutive items) is read as contiguous arrays rather than gathered element by
  // element: the distance test then vectorises.
  const std::size_t m = items.size();
  w.x.resize(m);
  w.y.resize(m);
  w.r.resize(m);
  const CandidateRows rows{w.x.data(), w.y.data(), w.r.data(), items.data()};
  std::size_t team = 0;  // threads the region got: the chunks [0, team) of the scratch

#pragma omp parallel num_threads(std::max(1, threads))
  {
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
    {
      team = nt;
      if (w.partner.size() < nt) w.partner.resize(nt);
      if (w.count.size() < nt) w.count.resize(nt);
    }  // implicit barrier: every thread sees the chunks
    for (std::size_t q = m * t / nt; q < m * (t + 1) / nt; ++q) {
      w.x[q] = x[items[q]];
      w.y[q] = y[items[q]];
      w.r[q] = r[items[q]];
    }
#pragma omp barrier
    const std::size_t lo = n * t / nt;
    const std::size_t hi = n * (t + 1) / nt;
    auto& part = w.partner[t];
    auto& count = w.count[t];
    part.clear();
    part.reserve((hi - lo) * 6);
    count.assign(hi - lo, 0);
    for (std::size_t i = lo; i < hi; ++i) {
      const int c = cell[i];
      const int gx = grid.cell_x(c), gy = grid.cell_y(c);
      const int x0 = std::max(0, gx - 1), x1 = std::min(grid.nx() - 1, gx + 1);
      const int y0 = std::max(0, gy - 1), y1 = std::min(grid.ny() - 1, gy + 1);
      const std::size_t before = part.size();
      std::size_t candidates = 0;
      for (int yy = y0; yy <= y1; ++yy)
        candidates += grid.start(yy * grid.nx() + x1 + 1) - grid.start(yy * grid.nx() + x0);
      part.resize(before + candidates);
      std::uint32_t* out = part.data() + before;
      const auto ii = static_cast<std::uint32_t>(i);
      const double xi = x[i], yi = y[i], ri = r[i];
      std::size_t kept = 0;
      for (int yy = y0; yy <= y1; ++yy)
        kept += keep_within_reach(grid.start(yy * grid.nx() + x0), grid.start(yy * grid.nx() + x1 + 1), rows, ii,
                                  xi, yi, ri, skin_m, out + kept);
      part.resize(before + kept);
      // Partners in increasing index order: the list's content then depends only on positions.
      // Soon after a spatial sort the stencil's items are already in that order.
      const auto first = part.begin() + static_cast<std::ptrdiff_t>(before);
      if (!std::is_sorted(first, part.end())) std::sort(first, part.end());
      count[i - lo] = static_cast<std::uint32_t>(part.size() - before);
    }
  }

  list.offset.resize(n + 1);
  list.offset[0] = 0;
  std::size_t i = 0;
  for (std::size_t c = 0; c < team; ++c)
    for (auto k : w.count[c]) {
      list.offset[i + 1] = list.offset[i] + k;
      ++i;
    }
  list.partner.clear();
  list.partner.reserve(list.offset[n]);
  for (std::size_t c = 0; c < team; ++c) list.partner.insert(list.partner.end(), w.partner[c].begin(), w.partner[c].end());
  list.shear_N.assign(list.partner.size(), 0.0);
#pragma omp parallel for schedule(static) num_threads(std::max(1, threads))
  for (std::size_t a = 0; a < n; ++a)
    for (std::uint32_t k = list.offset[a]; k < list.offset[a + 1]; ++k)
      list.shear_N[k] = carried_shear(old, static_cast<std::uint32_t>(a), list.partner[k]);
  finish_pair_list(list, n, p, threads);
}

PairList permute_pair_history(const PairList& old, const std::vector<std::uint32_t>& new_index) {
  struct Entry {
    std::uint32_t i, j;
    double shear;
  };
  std::vector<Entry> kept;
  const std::size_t n = old.elements();
  for (std::size_t a = 0; a < n; ++a)
    for (std::uint32_t k = old.offset[a]; k < old.offset[a + 1]; ++k) {
      if (old.shear_N[k] == 0.0) continue;
      std::uint32_t i = new_index[a], j = new_index[old.partner[k]];
      if (i > j) std::swap(i, j);
      kept.push_back({i, j, old.shear_N[k]});
    }
  std::sort(kept.begin(), kept.end(),
            [](const Entry& a, const Entry& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  PairList out;
  out.offset.assign(n + 1, 0);
  for (const auto& e : kept) ++out.offset[e.i + 1];
  for (std::size_t c = 0; c < n; ++c) out.offset[c + 1] += out.offset[c];
  for (const auto& e : kept) {
    out.partner.push_back(e.j);
    out.shear_N.push_back(e.shear);
  }
  return out;
}

}  // namespace rootdem
