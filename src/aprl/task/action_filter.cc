#include "aprl/task/action_filter.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace aprl {

FilterCoefficients DesignButterworthLowPass(double cutoff_hz, double sample_rate_hz) {
  if (!(cutoff_hz > 0.0 && cutoff_hz < 0.5 * sample_rate_hz)) {
    throw std::invalid_argument("filter cut-off " + std::to_string(cutoff_hz) + " Hz must be in (0, " +
                                std::to_string(0.5 * sample_rate_hz) + ") Hz (below Nyquist)");
  }
  // Pre-warping: the analogue prototype's cut-off is chosen so the digital one lands exactly on cutoff_hz.
  const double k = std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);
  const double k2 = k * k;
  const double n = 1.0 / (1.0 + std::numbers::sqrt2 * k + k2);
  FilterCoefficients c;
  c.b = {k2 * n, 2.0 * k2 * n, k2 * n};
  c.a = {1.0, 2.0 * (k2 - 1.0) * n, (1.0 - std::numbers::sqrt2 * k + k2) * n};
  return c;
}

ActionFilter::ActionFilter(double cutoff_hz, double sample_rate_hz) : enabled_(cutoff_hz > 0.0) {
  if (enabled_) coefficients_ = DesignButterworthLowPass(cutoff_hz, sample_rate_hz);
}

void ActionFilter::Reset(const JointVector& value) { history_ = {value, value, value, value}; }

JointVector ActionFilter::Filter(const JointVector& input) {
  if (!enabled_) return input;
  const auto& b = coefficients_.b;
  const auto& a = coefficients_.a;
  const JointVector output =
      b[0] * input + b[1] * history_.x1 + b[2] * history_.x2 - a[1] * history_.y1 - a[2] * history_.y2;
  history_.x2 = history_.x1;
  history_.x1 = input;
  history_.y2 = history_.y1;
  history_.y1 = output;
  return output;
}

}  // namespace aprl
