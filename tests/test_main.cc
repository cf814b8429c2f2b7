// Entry point shared by every test program: GoogleTest with the allocator tuned as in the real binary, so
// tests exercise the same memory behaviour as `aprl`.
#include <gtest/gtest.h>

#include "aprl/nn/allocator.h"

int main(int argc, char** argv) {
  aprl::TuneAllocator();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
