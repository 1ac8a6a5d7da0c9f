#include "sim/pair_kernel.hpp"

#include <algorithm>
#include <cmath>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "sim/contact_law.hpp"

namespace rootdem {

void pack_pair_rows(std::size_t begin, std::size_t end, const ParticleState& s, const ParticleProps& p,
                    PairKinematicRows& rows) {
  double* __restrict m = rows.motion.data();
  double* __restrict sp = rows.spin.data();
  for (std::size_t i = begin; i < end; ++i) {
    m[4 * i] = s.x[i];
    m[4 * i + 1] = s.y[i];
    m[4 * i + 2] = s.vx[i];
    m[4 * i + 3] = s.vy[i];
    sp[2 * i] = s.w[i] * p.radius_m[i];
    sp[2 * i + 1] = p.radius_m[i];
  }
}

namespace {

// One pair, in the order of operations the vector path reproduces lane by lane.
inline void pair_force(std::size_t k, const double* __restrict m, const double* __restrict sp,
                       const std::uint32_t* __restrict lower, const std::uint32_t* __restrict partner,
                       const std::uint32_t* __restrict kind, const ContactParams* __restrict table, double dt,
                       double* __restrict shear, double* __restrict force) {
  const std::size_t i = lower[k], j = partner[k];
  const double dx = m[4 * j] - m[4 * i], dy = m[4 * j + 1] - m[4 * i + 1];
  const double d = std::sqrt(dx * dx + dy * dy);
  // Coincident centres (never produced by the model) get a zero normal rather than a NaN.
  const double inv = 1.0 / std::max(d, 1e-300);
  const double nx = dx * inv, ny = dy * inv;
  const double dvx = m[4 * j + 2] - m[4 * i + 2], dvy = m[4 * j + 3] - m[4 * i + 3];
  const double vn = dvx * nx + dvy * ny;
  const double vt = -dvx * ny + dvy * nx - (sp[2 * i] + sp[2 * j]);
  const ContactForce f = voigt_contact(table[kind[k]], sp[2 * i + 1] + sp[2 * j + 1] - d, vn, vt, dt, shear[k]);
  double* out = force + PairList::kForceStride * k;
  out[0] = -f.normal_N * nx - f.shear_N * ny;
  out[1] = -f.normal_N * ny + f.shear_N * nx;
  out[2] = f.shear_N;
  out[3] = 0.0;
}

#if defined(__AVX__)

// Rows a, b, c, d of four doubles become the columns: a = (a0 b0 c0 d0), b = (a1 b1 c1 d1), ...
inline void transpose4(__m256d& a, __m256d& b, __m256d& c, __m256d& d) {
  const __m256d t0 = _mm256_unpacklo_pd(a, b), t1 = _mm256_unpackhi_pd(a, b);
  const __m256d t2 = _mm256_unpacklo_pd(c, d), t3 = _mm256_unpackhi_pd(c, d);
  a = _mm256_permute2f128_pd(t0, t2, 0x20);
  b = _mm256_permute2f128_pd(t1, t3, 0x20);
  c = _mm256_permute2f128_pd(t0, t2, 0x31);
  d = _mm256_permute2f128_pd(t1, t3, 0x31);
}

struct Lanes {
  __m256d x, y, vx, vy, wr, r;
};

// The rows of four elements as lanes.
inline Lanes load_lanes(const double* m, const double* sp, const std::uint32_t* e) {
  Lanes l;
  l.x = _mm256_load_pd(m + 4 * std::size_t(e[0]));
  l.y = _mm256_load_pd(m + 4 * std::size_t(e[1]));
  l.vx = _mm256_load_pd(m + 4 * std::size_t(e[2]));
  l.vy = _mm256_load_pd(m + 4 * std::size_t(e[3]));
  transpose4(l.x, l.y, l.vx, l.vy);
  const __m256d s02 = _mm256_loadu2_m128d(sp + 2 * std::size_t(e[2]), sp + 2 * std::size_t(e[0]));
  const __m256d s13 = _mm256_loadu2_m128d(sp + 2 * std::size_t(e[3]), sp + 2 * std::size_t(e[1]));
  l.wr = _mm256_unpacklo_pd(s02, s13);
  l.r = _mm256_unpackhi_pd(s02, s13);
  return l;
}

// Four pairs k..k+3. std::max(a, b) is (a < b ? b : a), which is _mm256_max_pd(b, a) bit for bit
// (the second operand is returned on ties and NaN), and std::min(a, b) is _mm256_min_pd(b, a); a
// ternary against 0.0 is a mask AND (+0.0 where false), as in the scalar law.
[[gnu::always_inline]] inline void pair_force4(std::size_t k, const double* m, const double* sp, const std::uint32_t* lower,
                        const std::uint32_t* partner, const std::uint32_t* kind, const ContactParams* table,
                        __m256d dt, double* shear, double* force) {
  const Lanes a = load_lanes(m, sp, lower + k), b = load_lanes(m, sp, partner + k);
  const ContactParams* c[4] = {table + kind[k], table + kind[k + 1], table + kind[k + 2], table + kind[k + 3]};
  __m256d kn = _mm256_loadu_pd(&c[0]->kn_N_m), ks = _mm256_loadu_pd(&c[1]->kn_N_m);
  __m256d cn = _mm256_loadu_pd(&c[2]->kn_N_m), cs = _mm256_loadu_pd(&c[3]->kn_N_m);
  transpose4(kn, ks, cn, cs);
  const __m256d mu = _mm256_set_pd(c[3]->mu, c[2]->mu, c[1]->mu, c[0]->mu);

  const __m256d zero = _mm256_setzero_pd(), sign = _mm256_set1_pd(-0.0);
  const __m256d dx = _mm256_sub_pd(b.x, a.x), dy = _mm256_sub_pd(b.y, a.y);
  const __m256d d = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)));
  const __m256d inv = _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_max_pd(_mm256_set1_pd(1e-300), d));
  const __m256d nx = _mm256_mul_pd(dx, inv), ny = _mm256_mul_pd(dy, inv);
  const __m256d dvx = _mm256_sub_pd(b.vx, a.vx), dvy = _mm256_sub_pd(b.vy, a.vy);
  const __m256d vn = _mm256_add_pd(_mm256_mul_pd(dvx, nx), _mm256_mul_pd(dvy, ny));
  const __m256d vt = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(_mm256_xor_pd(dvx, sign), ny), _mm256_mul_pd(dvy, nx)),
                                   _mm256_add_pd(a.wr, b.wr));
  const __m256d overlap = _mm256_sub_pd(_mm256_add_pd(a.r, b.r), d);

  // voigt_contact (contact_law.hpp), eqs. (1)-(5).
  const __m256d touching = _mm256_cmp_pd(overlap, zero, _CMP_GT_OQ);
  const __m256d en = _mm256_mul_pd(kn, overlap);
  const __m256d es = _mm256_add_pd(_mm256_loadu_pd(shear + k), _mm256_mul_pd(_mm256_mul_pd(ks, vt), dt));
  const __m256d limit = _mm256_max_pd(zero, _mm256_mul_pd(mu, en));
  const __m256d sliding = _mm256_cmp_pd(_mm256_andnot_pd(sign, es), limit, _CMP_GT_OQ);
  const __m256d capped = _mm256_max_pd(_mm256_xor_pd(limit, sign), _mm256_min_pd(limit, es));
  const __m256d dashpot = _mm256_andnot_pd(sliding, _mm256_mul_pd(cs, vt));
  _mm256_storeu_pd(shear + k, _mm256_and_pd(touching, capped));
  const __m256d fn = _mm256_and_pd(touching, _mm256_sub_pd(en, _mm256_mul_pd(cn, vn)));
  const __m256d fs = _mm256_and_pd(touching, _mm256_add_pd(capped, dashpot));

  const __m256d minus_fn = _mm256_xor_pd(fn, sign);
  __m256d fx = _mm256_sub_pd(_mm256_mul_pd(minus_fn, nx), _mm256_mul_pd(fs, ny));
  __m256d fy = _mm256_add_pd(_mm256_mul_pd(minus_fn, ny), _mm256_mul_pd(fs, nx));
  __m256d ft = fs, pad = zero;
  transpose4(fx, fy, ft, pad);  // lanes of four pairs -> the four pairs' records
  double* out = force + PairList::kForceStride * k;
  _mm256_store_pd(out, fx);
  _mm256_store_pd(out + 4, fy);
  _mm256_store_pd(out + 8, ft);
  _mm256_store_pd(out + 12, pad);
}

#endif

}  // namespace

void pair_kernel(std::size_t begin, std::size_t end, const PairKinematicRows& rows, PairList& L,
                 const ContactParams* table, double dt) {
  const double* m = rows.motion.data();
  const double* sp = rows.spin.data();
  std::size_t k = begin;
#if defined(__AVX__)
  const __m256d dt4 = _mm256_set1_pd(dt);
  for (; k + 4 <= end; k += 4)
    pair_force4(k, m, sp, L.lower.data(), L.partner.data(), L.kind.data(), table, dt4, L.shear_N.data(),
                L.force.data());
#endif
  for (; k < end; ++k)
    pair_force(k, m, sp, L.lower.data(), L.partner.data(), L.kind.data(), table, dt, L.shear_N.data(), L.force.data());
}

}  // namespace rootdem
