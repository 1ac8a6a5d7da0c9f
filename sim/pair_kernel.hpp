#pragma once
// The detected-contact kernel: the Voigt law of contact_law.hpp on every listed soil pair. Each
// element's kinematics are packed into two short rows before the pass, so a pair's partner costs
// two row loads instead of six scattered ones per element, and four pairs are transposed into
// lanes with shuffles (AVX) rather than assembled one double at a time.
#include <cstddef>
#include <cstdint>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "sim/contact_params.hpp"
#include "sim/pair_list.hpp"
#include "sim/pair_rows.hpp"

namespace rootdem {

// The law on pairs [begin, end) of `pairs`: updates their shear springs and writes each pair's
// force record (pair_list.hpp: the force on the lower element, the shear force). `table` is the
// species contact table indexed by the pair's kind. The same arithmetic, operation for operation,
// with or without AVX.
void pair_kernel(std::size_t begin, std::size_t end, const PairKinematicRows& rows, PairList& pairs,
                 const ContactParams* table, double dt_s);

// The force and torque that element i's listed pairs put on it, added to (fx, fy) and returned as
// the sum of shear forces (the torque over r_i): its own pairs (it is the lower index) in list
// order, then the pairs where it is the upper partner (their force reversed), so the order of
// the additions is fixed whatever the threads. One 32-byte record per pair is one vector add.
[[gnu::always_inline]] inline double add_pair_forces(const PairList& L, std::uint32_t i, double& fx, double& fy) {
  const double* rec = L.force.data();
  constexpr std::size_t S = PairList::kForceStride;
  const std::uint32_t* own = L.own_rows.data() + std::size_t(i) * PairList::kOwnSlots;
  const std::uint32_t* rev = L.rev_rows.data() + std::size_t(i) * PairList::kRevSlots;
#if defined(__AVX__)
  // Lane by lane the scalar sums below: (fx, fy, shear sum, unused); x − a is x + (−a) exactly.
  __m256d acc = _mm256_set_pd(0.0, 0.0, fy, fx);
  const __m256d reverse = _mm256_set_pd(0.0, 0.0, -0.0, -0.0);
  for (std::uint32_t q = 0; q < PairList::kOwnSlots; ++q) acc = _mm256_add_pd(acc, _mm256_load_pd(rec + S * own[q]));
  for (std::uint32_t k = L.offset[i] + PairList::kOwnSlots; k < L.offset[i + 1]; ++k)
    acc = _mm256_add_pd(acc, _mm256_load_pd(rec + S * k));
  for (std::uint32_t q = 0; q < PairList::kRevSlots; ++q)
    acc = _mm256_add_pd(acc, _mm256_xor_pd(_mm256_load_pd(rec + S * rev[q]), reverse));
  // Elements with more upper partners than the row holds (rare: a large disk among small ones).
  for (std::uint32_t q = L.rev_offset[i] + PairList::kRevSlots; q < L.rev_offset[i + 1]; ++q)
    acc = _mm256_add_pd(acc, _mm256_xor_pd(_mm256_load_pd(rec + S * L.rev_pair[q]), reverse));
  alignas(32) double out[4];
  _mm256_store_pd(out, acc);
  fx = out[0];
  fy = out[1];
  return out[2];
#else
  double tq = 0;
  auto add = [&](std::size_t k) {
    fx += rec[S * k];
    fy += rec[S * k + 1];
    tq += rec[S * k + 2];
  };
  auto subtract = [&](std::size_t k) {
    fx -= rec[S * k];
    fy -= rec[S * k + 1];
    tq += rec[S * k + 2];
  };
  for (std::uint32_t q = 0; q < PairList::kOwnSlots; ++q) add(own[q]);
  for (std::uint32_t k = L.offset[i] + PairList::kOwnSlots; k < L.offset[i + 1]; ++k) add(k);
  for (std::uint32_t q = 0; q < PairList::kRevSlots; ++q) subtract(rev[q]);
  for (std::uint32_t q = L.rev_offset[i] + PairList::kRevSlots; q < L.rev_offset[i + 1]; ++q) subtract(L.rev_pair[q]);
  return tq;
#endif
}

}  // namespace rootdem
