// The seeded random generator every component owns (xoshiro256**), with a state that can be saved.
// One generator per component, derived from the run seed and the component's name, keeps runs reproducible.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace aprl {

class Rng {
 public:
  using State = std::array<uint64_t, 4>;

  // A generator for `component` of the run with `seed`; different names give independent streams.
  explicit Rng(uint64_t seed, std::string_view component = "");

  // Next raw 64-bit draw.
  uint64_t NextU64();
  // Uniform in [0, 1).
  double Uniform();
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Standard normal (Box-Muller; uses two uniforms per call so the state alone describes the stream).
  double Normal();
  // Fills n standard normal floats, two per pair of uniforms.
  void FillNormal(float* out, int n);
  // Uniform integer in [0, n).
  uint64_t Below(uint64_t n);

  const State& state() const { return state_; }
  void set_state(const State& state) { state_ = state; }

 private:
  State state_;
};

// The state as four decimal words and back, for text formats (safetensors metadata); ParseRngState throws
// InputError naming `origin` (the file) for text that is not four 64-bit decimal words.
std::string RngStateText(const Rng::State& state);
Rng::State ParseRngState(const std::string& text, const std::string& origin);

}  // namespace aprl
