#include "aprl/nn/allocator.h"

#include <malloc.h>

namespace aprl {

void TuneAllocator() {
  // Serve blocks up to glibc's largest allowed threshold (32 MiB) from the heap arena instead of fresh
  // mmaps, and never trim the arena's top, so freed packing buffers are reused without page faults.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_TOP_PAD, 64 << 20);
}

}  // namespace aprl
