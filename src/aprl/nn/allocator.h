// Start-up tuning of glibc malloc for the network code.
// Eigen's packing buffers for large products go to the heap; without this they are returned to the system
// after every product, which costs a page fault storm and about 3x in update time (perf_notes.md).
#pragma once

namespace aprl {

// Keeps freed blocks in the process instead of unmapping them. Call once, first thing in main.
void TuneAllocator();

}  // namespace aprl
