#pragma once
// A std::vector allocator that places the first element on an `Align`-byte boundary, so that
// fixed-size rows of a packed array never straddle a cache line.
#include <cstddef>
#include <new>
#include <vector>

namespace rootdem {

template <class T, std::size_t Align>
struct AlignedAllocator {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = AlignedAllocator<U, Align>;
  };
  AlignedAllocator() = default;
  template <class U>
  explicit AlignedAllocator(const AlignedAllocator<U, Align>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{Align})); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t{Align}); }
  friend bool operator==(const AlignedAllocator&, const AlignedAllocator&) { return true; }
  friend bool operator!=(const AlignedAllocator&, const AlignedAllocator&) { return false; }
};

// A vector of doubles whose data starts on a cache line (64 bytes).
using CacheAlignedDoubles = std::vector<double, AlignedAllocator<double, 64>>;

}  // namespace rootdem
