#include "aprl/task/reward_functions.h"

#include <algorithm>
#include <cmath>

namespace aprl {

double NearQuadraticBound(double value, double target, double margin, double power) {
  const double f = (value - target) / margin;
  const double c = std::clamp(f, -1.0, 1.0);
  return 1.0 - std::pow(std::abs(c), power) - std::abs(f - c);
}

double PoseTolerance(double deviation, double margin) {
  const double excess = std::abs(deviation) - margin;
  if (excess <= 0.0) return 1.0;
  const double d = excess / margin;
  return std::pow(0.6, d * d);
}

double YawChangeScore(double change, double margin) {
  const double x = change / margin;
  const double inside = std::clamp(x, 0.0, 1.0);
  const double outside = std::max(0.0, x - 1.0);
  return 1.0 - 0.9 * std::pow(inside, 1.6) + 0.1 * std::exp(-outside * outside / 0.25);
}

}  // namespace aprl
