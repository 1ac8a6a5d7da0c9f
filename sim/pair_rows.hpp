#pragma once
// The pair kernel's input (pair_kernel.hpp): each soil element's kinematics packed into two short
// rows, so that a partner is two loads. Apart from the kernel so that World, which owns the rows,
// does not pull in the kernel's vector intrinsics.
#include <cstddef>

#include "common/aligned_allocator.hpp"
#include "sim/particles.hpp"

namespace rootdem {

// Rows the kernel reads, one pair of rows per soil element, packed from the state each pass.
struct PairKinematicRows {
  CacheAlignedDoubles motion;  // 4 per element: x, y, vx, vy
  CacheAlignedDoubles spin;    // 2 per element: w·r (the contact point's speed from spin), r
  void resize(std::size_t elements) {
    motion.resize(4 * elements);
    spin.resize(2 * elements);
  }
};

// Packs elements [begin, end) of the state into `rows` (sized for them beforehand); defined with
// the kernel in pair_kernel.cpp.
void pack_pair_rows(std::size_t begin, std::size_t end, const ParticleState& state, const ParticleProps& props,
                    PairKinematicRows& rows);

}  // namespace rootdem
