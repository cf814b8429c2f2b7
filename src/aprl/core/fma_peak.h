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
// The same with AVX-512 BF16 dot products (vdpbf16ps: 2 BF16 products per FP32 lane, FP32 accumulation,
// 4 FLOP per lane), the peak of the onednn_bf16 kernel; gflops 0 in a build without AVX512_BF16.
FmaPeak MeasureBf16Peak(int threads, double seconds = 0.2, int repetitions = 5);

}  // namespace aprl
