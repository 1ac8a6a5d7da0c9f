#pragma once
// Verlet list of element pairs that may touch before the next rebuild (centre distance below
// r_i + r_j + skin), with the per-contact shear-spring history carried across rebuilds.
// Each pair is stored once, under its lower index i, so the pairs of i are a contiguous range;
// `rev_*` lists, for every element, the pairs in which it is the upper partner. Per-pair force
// buffers let the force pass run in parallel without atomics and sum in a fixed order, which makes
// results independent of the thread count.
#include <cstdint>
#include <vector>

#include "common/aligned_allocator.hpp"
#include "sim/cell_grid.hpp"
#include "sim/particles.hpp"

namespace rootdem {

struct PairList {
  std::vector<std::uint32_t> offset;      // size n+1
  std::vector<std::uint32_t> partner;     // j of each pair (j > i)
  std::vector<std::uint32_t> lower;       // i of each pair
  std::vector<std::uint32_t> kind;        // species-pair index of each pair (into the contact table)
  std::vector<double> shear_N;            // e_s history of each pair (0 when not touching)
  std::vector<std::uint32_t> rev_offset;  // size n+1
  std::vector<std::uint32_t> rev_pair;    // pair indices where the element is the upper partner
  // The first kRevSlots reverse pairs of every element in fixed-width rows, padded with the index
  // of an always-zero force record, so the upper partner's sum is a branch-free loop.
  static constexpr std::uint32_t kRevSlots = 5;
  std::vector<std::uint32_t> rev_rows;
  // The same for the pairs an element owns (it is their lower index).
  static constexpr std::uint32_t kOwnSlots = 5;
  std::vector<std::uint32_t> own_rows;
  // Per-step output of the force pass, one record of kForceStride doubles per pair: the force on
  // the lower element i (fx, fy; j gets the opposite), the shear force fs, whose moment r·F_s acts
  // with the same sign on both, and a zero. A record is one aligned 32-byte load for the sums
  // (pair_kernel.hpp); one extra record at the end stays zero for the padded rows.
  static constexpr std::size_t kForceStride = 4;
  CacheAlignedDoubles force;

  std::size_t pairs() const { return partner.size(); }
  std::size_t elements() const { return offset.empty() ? 0 : offset.size() - 1; }
};

// Working buffers of a build, kept by the caller from one rebuild to the next: growing fresh ones
// page-faults, and threads faulting at once wait on each other in the kernel.
struct PairListScratch {
  std::vector<double> x, y, r;                       // candidates in the grid's item order
  std::vector<std::vector<std::uint32_t>> partner;   // per thread: the partners its chunk found
  std::vector<std::vector<std::uint32_t>> count;     // per thread: partners per element of its chunk
};

// Rebuilds `list` for elements [0, count) binned in `grid`, carrying shear history from `old`
// (which must use the same element indexing and be another object than `list`). Parallel over
// contiguous chunks of i, concatenated in order, so the list does not depend on the thread count.
// `scratch` may be null (the build then uses buffers of its own).
void build_pair_list(const ParticleState& s, const ParticleProps& p, const CellGrid& grid,
                     std::size_t count, double skin_m, const PairList& old, PairList& list, int threads,
                     PairListScratch* scratch = nullptr);

// Derives the lower-index, species-pair, reverse lists and force buffers from offset/partner (after
// a build or load), the per-element parts on up to `threads` threads (the result does not depend
// on how many).
void finish_pair_list(PairList& list, std::size_t n, const ParticleProps& props, int threads = 1);

// Re-indexes a list after particles were permuted: new_index[old] gives each element's new index.
// Only pairs with non-zero history are kept (the others carry nothing).
PairList permute_pair_history(const PairList& old, const std::vector<std::uint32_t>& new_index);

}  // namespace rootdem
