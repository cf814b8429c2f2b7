#include "aprl/robot/go1/foot_force.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aprl {
namespace {

double CountsPerNewton(int leg) {
  return (go1::kFootForceContact[leg] - go1::kFootForceNoContact[leg]) / go1::kFootForceContactNewtons;
}

}  // namespace

double FootForceNewtons(int leg, int16_t raw) {
  return (raw - go1::kFootForceNoContact[leg]) / CountsPerNewton(leg);
}

int16_t FootForceRaw(int leg, double newtons) {
  const double raw = std::round(go1::kFootForceNoContact[leg] + newtons * CountsPerNewton(leg));
  return static_cast<int16_t>(
      std::clamp<double>(raw, std::numeric_limits<int16_t>::min(), std::numeric_limits<int16_t>::max()));
}

}  // namespace aprl
