// The machine's FP32 fused-multiply-add peak, measured where it is quoted: `aprl bench` divides its
// achieved GFLOP/s by it, so a figure from a shared or throttled host is read against that host's own peak.
#pragma once

namespace aprl {

struct FmaPeak {
  int threads = 1;
  int vector_floats = 1;  // floats per FMA instruction of this build (16 with AVX-512, 8 with AVX2)
  double gflops = 0;      // best of the repetitions, all threads together
};

// Runs independent FMA chains on `threads` threads for about `seconds` in all, `repetitions` times, and
// returns the fastest repetition's rate (2 FLOP per lane per FMA).
FmaPeak MeasureFmaPeak(int threads, double seconds = 0.2, int repetitions = 5);

}  // namespace aprl
