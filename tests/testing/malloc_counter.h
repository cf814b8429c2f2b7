// Counts malloc calls while a scope is active, by interposing malloc in the test program (glibc's own
// allocator does the work). Include it in exactly one file of a test program: it defines malloc.
#pragma once

#include <malloc.h>

#include <atomic>
#include <cstdlib>

extern "C" void* __libc_malloc(size_t size);

namespace aprl::testing {

inline std::atomic<bool> malloc_counting{false};
inline std::atomic<long> malloc_calls{0};

// malloc calls made between construction and calls() (from any thread).
class MallocCounter {
 public:
  MallocCounter() {
    malloc_calls = 0;
    malloc_counting = true;
  }
  ~MallocCounter() { malloc_counting = false; }
  long calls() const { return malloc_calls.load(); }
};

}  // namespace aprl::testing

extern "C" void* malloc(size_t size) {
  if (aprl::testing::malloc_counting.load(std::memory_order_relaxed)) {
    aprl::testing::malloc_calls.fetch_add(1, std::memory_order_relaxed);
  }
  return __libc_malloc(size);
}
