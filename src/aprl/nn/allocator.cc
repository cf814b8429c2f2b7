#include "aprl/nn/allocator.h"

#include <malloc.h>

namespace aprl {

void TuneAllocator() {
  // Serve every size from the heap arena (never a fresh mmap) and never trim the arena's top.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_TOP_PAD, 64 << 20);
}

}  // namespace aprl
