#include "workflow/memory_reuse.hpp"

#include <malloc.h>

namespace rootdem::workflow {

void reuse_freed_memory() {
  // 1 GiB: allocations up to this come from the heap, and the heap is not trimmed below it.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace rootdem::workflow
