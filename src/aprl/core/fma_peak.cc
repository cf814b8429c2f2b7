#include "aprl/core/fma_peak.h"

#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

namespace aprl {
namespace {

// Enough chains in flight to cover the FMA latency (4 cycles) on two pipes, and few enough for the registers.
constexpr int kChains = 12;
constexpr int64_t kIterationsPerCheck = 1 << 16;

#if defined(__AVX512F__)
constexpr int kFloats = 16;
using Vec = __m512;
inline Vec Splat(float x) { return _mm512_set1_ps(x); }
inline Vec Fma(Vec a, Vec b, Vec c) { return _mm512_fmadd_ps(a, b, c); }
inline float Sum(Vec v) { return _mm512_reduce_add_ps(v); }
#elif defined(__FMA__)
constexpr int kFloats = 8;
using Vec = __m256;
inline Vec Splat(float x) { return _mm256_set1_ps(x); }
inline Vec Fma(Vec a, Vec b, Vec c) { return _mm256_fmadd_ps(a, b, c); }
inline float Sum(Vec v) {
  alignas(32) float lanes[8];
  _mm256_store_ps(lanes, v);
  float s = 0;
  for (float x : lanes) s += x;
  return s;
}
#else
constexpr int kFloats = 1;
using Vec = float;
inline Vec Splat(float x) { return x; }
inline Vec Fma(Vec a, Vec b, Vec c) { return std::fma(a, b, c); }
inline float Sum(Vec v) { return v; }
#endif

// The FP32 FMA of this build's widest vectors.
struct Fp32Fma {
  static constexpr int kFloats = aprl::kFloats;
  static constexpr double kFlopPerLane = 2;
  using Acc = Vec;
  using Operand = Vec;
  static Operand Multiplier() { return Splat(0.999999f); }
  static Operand Addend() { return Splat(1e-7f); }
  static Acc Step(Acc acc, Operand a, Operand b) { return Fma(acc, a, b); }
};

#if defined(__AVX512BF16__)
// vdpbf16ps: each FP32 lane adds the products of two BF16 pairs.
struct Bf16Dot {
  static constexpr int kFloats = 16;
  static constexpr double kFlopPerLane = 4;
  using Acc = __m512;
  using Operand = __m512bh;
  static Operand Multiplier() { return _mm512_cvtne2ps_pbh(_mm512_set1_ps(1e-3f), _mm512_set1_ps(1e-3f)); }
  static Operand Addend() { return Multiplier(); }
  static Acc Step(Acc acc, Operand a, Operand b) { return _mm512_dpbf16_ps(acc, a, b); }
};
#endif

// Runs `iterations` rounds of kChains dependent chains of Op; the result is returned so that it is computed.
template <typename Op>
float Chains(int64_t iterations) {
  typename Op::Acc acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = Splat(1.0f + 0.01f * static_cast<float>(c));
  const typename Op::Operand a = Op::Multiplier(), b = Op::Addend();
  for (int64_t i = 0; i < iterations; ++i) {
    for (int c = 0; c < kChains; ++c) acc[c] = Op::Step(acc[c], a, b);
  }
  float s = 0;
  for (int c = 0; c < kChains; ++c) s += Sum(acc[c]);
  return s;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void CheckArguments(int threads, double seconds, int repetitions) {
  if (threads < 1 || repetitions < 1 || !(seconds > 0)) {
    throw std::invalid_argument(
        "MeasureFmaPeak: threads and repetitions must be at least 1, seconds positive");
  }
}

template <typename Op>
FmaPeak MeasurePeak(int threads, double seconds, int repetitions) {
  CheckArguments(threads, seconds, repetitions);
  // Calibrate the iteration count on one thread so that a repetition lasts about seconds / repetitions.
  int64_t iterations = kIterationsPerCheck;
  for (;;) {
    const auto start = std::chrono::steady_clock::now();
    volatile float sink = Chains<Op>(iterations);
    (void)sink;
    const double t = SecondsSince(start);
    if (t >= 0.2 * seconds / repetitions || iterations > (int64_t{1} << 40)) {
      iterations =
          std::max<int64_t>(kIterationsPerCheck,
                            static_cast<int64_t>(iterations * (seconds / repetitions) / std::max(t, 1e-9)));
      break;
    }
    iterations *= 4;
  }
  FmaPeak peak{.threads = threads, .vector_floats = Op::kFloats};
  for (int r = 0; r < repetitions; ++r) {
    std::vector<std::thread> workers;
    std::vector<float> sinks(threads);
    const auto start = std::chrono::steady_clock::now();
    for (int t = 0; t < threads; ++t)
      workers.emplace_back([&sinks, t, iterations] { sinks[t] = Chains<Op>(iterations); });
    for (std::thread& w : workers) w.join();
    const double t = SecondsSince(start);
    const double flop = Op::kFlopPerLane * Op::kFloats * kChains * static_cast<double>(iterations) * threads;
    peak.gflops = std::max(peak.gflops, flop / t * 1e-9);
  }
  return peak;
}

}  // namespace

FmaPeak MeasureFmaPeak(int threads, double seconds, int repetitions) {
  return MeasurePeak<Fp32Fma>(threads, seconds, repetitions);
}

FmaPeak MeasureBf16Peak(int threads, double seconds, int repetitions) {
#if defined(__AVX512BF16__)
  return MeasurePeak<Bf16Dot>(threads, seconds, repetitions);
#else
  CheckArguments(threads, seconds, repetitions);
  return FmaPeak{.threads = threads, .vector_floats = 0, .gflops = 0};
#endif
}

}  // namespace aprl
