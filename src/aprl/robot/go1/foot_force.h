// The calibration of the Go1's foot sensors (spec §7.2): they report raw counts, n with the foot in the air
// and h standing. The released code observes (raw − n)/(h − n); we map n to 0 N and h to 50 N, the scale the
// task divides every foot force by, so the task sees the released code's value and the velocity
// estimator's 10 N contact threshold is the released code's 0.8·n + 0.2·h.
#pragma once

#include <array>
#include <cstdint>

namespace aprl {
namespace go1 {

inline constexpr std::array<double, 4> kFootForceNoContact = {36, 120, 90, 130};  // n, FR, FL, RR, RL
inline constexpr std::array<double, 4> kFootForceContact = {120, 230, 340, 380};  // h
inline constexpr double kFootForceContactNewtons = 50.0;  // what h maps to (the task's kFootForceScale)

}  // namespace go1

// The calibrated force of `leg`'s raw reading, N (may be negative below n).
double FootForceNewtons(int leg, int16_t raw);
// The raw reading that calibrates to `newtons` (the emulator's side), saturated to int16.
int16_t FootForceRaw(int leg, double newtons);

}  // namespace aprl
