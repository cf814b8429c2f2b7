#include "aprl/core/random.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Core>

#include "aprl/core/error.h"

namespace aprl {
namespace {

uint64_t SplitMix64(uint64_t& x) {
  uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// FNV-1a: a stable hash of the component name (std::hash is not stable across library versions).
uint64_t HashName(std::string_view name) {
  uint64_t h = 0xCBF29CE484222325ull;
  for (char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ull;
  }
  return h;
}

uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

Rng::Rng(uint64_t seed, std::string_view component) {
  uint64_t x = seed ^ HashName(component);
  for (auto& s : state_) s = SplitMix64(x);
}

uint64_t Rng::NextU64() {
  const uint64_t result = Rotl(state_[1] * 5, 7) * 9;
  const uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = Rotl(state_[3], 45);
  return result;
}

double Rng::Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

double Rng::Normal() {
  const double u1 = 1.0 - Uniform();  // in (0, 1], so the log is finite
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void Rng::FillNormal(float* out, int n) {
  // Box-Muller in float over blocks, so Eigen's vectorised log, sqrt, sin and cos do the work: the policy
  // noise of one update (5120 × 12 values) would otherwise cost about a millisecond.
  constexpr int kBlock = 256;
  Eigen::Array<float, kBlock, 1> u1, u2;
  for (int start = 0; start < n; start += 2 * kBlock) {
    const int pairs = std::min(kBlock, (n - start + 1) / 2);
    for (int i = 0; i < pairs; ++i) {
      const uint64_t bits = NextU64();
      // Two 24-bit uniforms per draw; u1 in (0, 1] keeps the logarithm finite.
      u1[i] = static_cast<float>((bits >> 40) + 1) * 0x1.0p-24f;
      u2[i] = static_cast<float>((bits >> 16) & 0xFFFFFF) * 0x1.0p-24f;
    }
    const auto r = (-2.0f * u1.head(pairs).log()).sqrt();
    const auto angle = (2.0f * std::numbers::pi_v<float>) * u2.head(pairs);
    Eigen::Array<float, kBlock, 1> c, s;
    c.head(pairs) = r * angle.cos();
    s.head(pairs) = r * angle.sin();
    for (int i = 0; i < pairs; ++i) {
      out[start + 2 * i] = c[i];
      if (start + 2 * i + 1 < n) out[start + 2 * i + 1] = s[i];
    }
  }
}

std::string RngStateText(const Rng::State& s) {
  return std::to_string(s[0]) + " " + std::to_string(s[1]) + " " + std::to_string(s[2]) + " " + std::to_string(s[3]);
}

Rng::State ParseRngState(const std::string& text, const std::string& origin) {
  Rng::State s;
  size_t pos = 0;
  try {
    for (auto& word : s) {
      size_t used = 0;
      word = std::stoull(text.substr(pos), &used);
      pos += used;
    }
  } catch (const std::exception&) {
    throw InputError(origin + ": malformed generator state '" + text + "'");
  }
  if (text.find_first_not_of(" ", pos) != std::string::npos) {
    throw InputError(origin + ": malformed generator state '" + text + "'");
  }
  return s;
}

uint64_t Rng::Below(uint64_t n) {
  // Lemire's multiply-shift with rejection: unbiased for any n.
  uint64_t x = NextU64();
  __uint128_t m = static_cast<__uint128_t>(x) * n;
  uint64_t low = static_cast<uint64_t>(m);
  if (low < n) {
    const uint64_t threshold = -n % n;
    while (low < threshold) {
      x = NextU64();
      m = static_cast<__uint128_t>(x) * n;
      low = static_cast<uint64_t>(m);
    }
  }
  return static_cast<uint64_t>(m >> 64);
}

}  // namespace aprl
