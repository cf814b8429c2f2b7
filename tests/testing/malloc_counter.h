// Counts malloc calls while a scope is active, by interposing malloc in the test program (glibc's own
// allocator does the work). Include it in exactly one file of a test program: it defines malloc.
#pragma once

#include <malloc.h>

#include <atomic>
#include <cstdlib>

extern "C" void* __libc_malloc(size_t size);

namespace aprl::testing {

// oneDNN's matmul keeps each call's arguments in small heap maps: bookkeeping of at most this many bytes an
// allocation, never a buffer (freed buffers are what brings the page-fault storm back).
inline constexpr size_t kOneDnnBookkeepingBytes = 128;

inline std::atomic<bool> malloc_counting{false};
inline std::atomic<long> malloc_calls{0};
inline std::atomic<size_t> malloc_largest{0};

// malloc calls made between construction and calls() (from any thread), and the largest size asked for.
class MallocCounter {
 public:
  MallocCounter() {
    malloc_calls = 0;
    malloc_largest = 0;
    malloc_counting = true;
  }
  ~MallocCounter() { malloc_counting = false; }
  long calls() const { return malloc_calls.load(); }
  size_t largest() const { return malloc_largest.load(); }
};

}  // namespace aprl::testing

extern "C" void* malloc(size_t size) {
  if (aprl::testing::malloc_counting.load(std::memory_order_relaxed)) {
    aprl::testing::malloc_calls.fetch_add(1, std::memory_order_relaxed);
    size_t largest = aprl::testing::malloc_largest.load(std::memory_order_relaxed);
    while (size > largest && !aprl::testing::malloc_largest.compare_exchange_weak(largest, size)) {
    }
  }
  return __libc_malloc(size);
}
