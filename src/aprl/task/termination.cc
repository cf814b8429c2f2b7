#include "aprl/task/termination.h"

#include <cmath>
#include <numbers>

namespace aprl {
namespace {

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace

bool IsFall(const EulerAngles& angles, const TaskSettings& settings) {
  return std::abs(angles.roll) > Radians(settings.max_abs_roll_deg) ||
         angles.pitch < Radians(settings.min_pitch_deg) || angles.pitch > Radians(settings.max_pitch_deg);
}

}  // namespace aprl
