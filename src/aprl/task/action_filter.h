// The second-order Butterworth low-pass on the joint targets (spec §2.4), one channel per joint.
// It smooths the policy's commands at the control rate; its histories start at the nominal pose each episode.
#pragma once

#include <array>

#include "aprl/robot/go1_constants.h"

namespace aprl {

// y[n] = b0 x[n] + b1 x[n−1] + b2 x[n−2] − a1 y[n−1] − a2 y[n−2], with a0 = 1.
struct FilterCoefficients {
  std::array<double, 3> b = {1.0, 0.0, 0.0};
  std::array<double, 3> a = {1.0, 0.0, 0.0};
};

// Low-pass Butterworth of order 2 by the bilinear transform with pre-warping (as scipy's butter(2, Wn)).
// Requires 0 < cutoff_hz < sample_rate_hz / 2.
FilterCoefficients DesignButterworthLowPass(double cutoff_hz, double sample_rate_hz);

// The last two inputs and outputs of every channel: the filter's whole memory.
struct FilterHistory {
  JointVector x1 = JointVector::Zero();  // x[n−1]
  JointVector x2 = JointVector::Zero();  // x[n−2]
  JointVector y1 = JointVector::Zero();  // y[n−1]
  JointVector y2 = JointVector::Zero();  // y[n−2]
};

class ActionFilter {
 public:
  // A cut-off of 0 Hz gives a filter that passes its input through unchanged.
  ActionFilter(double cutoff_hz, double sample_rate_hz);

  // Sets every history to `value`, so a constant input `value` passes unchanged from the first step.
  void Reset(const JointVector& value);
  // The filtered value of the next input.
  JointVector Filter(const JointVector& input);

  bool enabled() const { return enabled_; }
  const FilterCoefficients& coefficients() const { return coefficients_; }
  const FilterHistory& history() const { return history_; }
  void set_history(const FilterHistory& history) { history_ = history; }

 private:
  bool enabled_;
  FilterCoefficients coefficients_;
  FilterHistory history_;
};

}  // namespace aprl
