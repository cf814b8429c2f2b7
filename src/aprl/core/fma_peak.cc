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

// Runs `iterations` rounds of kChains dependent FMA chains; the result is returned so that it is computed.
float Chains(int64_t iterations) {
  Vec acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = Splat(1.0f + 0.01f * static_cast<float>(c));
  const Vec a = Splat(0.999999f), b = Splat(1e-7f);
  for (int64_t i = 0; i < iterations; ++i) {
    for (int c = 0; c < kChains; ++c) acc[c] = Fma(acc[c], a, b);
  }
  float s = 0;
  for (int c = 0; c < kChains; ++c) s += Sum(acc[c]);
  return s;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

FmaPeak MeasureFmaPeak(int threads, double seconds, int repetitions) {
  if (threads < 1 || repetitions < 1 || !(seconds > 0)) {
    throw std::invalid_argument(
        "MeasureFmaPeak: threads and repetitions must be at least 1, seconds positive");
  }
  // Calibrate the iteration count on one thread so that a repetition lasts about seconds / repetitions.
  int64_t iterations = kIterationsPerCheck;
  for (;;) {
    const auto start = std::chrono::steady_clock::now();
    volatile float sink = Chains(iterations);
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
  FmaPeak peak{.threads = threads, .vector_floats = kFloats};
  for (int r = 0; r < repetitions; ++r) {
    std::vector<std::thread> workers;
    std::vector<float> sinks(threads);
    const auto start = std::chrono::steady_clock::now();
    for (int t = 0; t < threads; ++t)
      workers.emplace_back([&sinks, t, iterations] { sinks[t] = Chains(iterations); });
    for (std::thread& w : workers) w.join();
    const double t = SecondsSince(start);
    const double flop = 2.0 * kFloats * kChains * static_cast<double>(iterations) * threads;
    peak.gflops = std::max(peak.gflops, flop / t * 1e-9);
  }
  return peak;
}

}  // namespace aprl
