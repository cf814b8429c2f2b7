// Adam (Kingma & Ba) over a list of parameters, with the bias-corrected step of optax.adam.
// Moments are allocated once; Step() reads each parameter's grad and updates its value in place.
#pragma once

#include <cstdint>
#include <vector>

#include "aprl/nn/parameter.h"

namespace aprl {

struct AdamSettings {
  float learning_rate = 3e-4f;
  float beta1 = 0.9f;
  float beta2 = 0.999f;
  float epsilon = 1e-8f;
};

class Adam {
 public:
  Adam(ParameterList params, const AdamSettings& settings);

  // One update of every parameter from its current gradient.
  void Step();
  // Zeroes the moments and the step count (a fresh optimizer for re-initialised networks).
  void Reset();

  int64_t steps() const { return steps_; }
  void set_steps(int64_t steps) { steps_ = steps; }
  // First and second moments, one per parameter, for checkpoints.
  std::vector<Eigen::MatrixXf>& first_moments() { return m_; }
  std::vector<Eigen::MatrixXf>& second_moments() { return v_; }
  const ParameterList& parameters() const { return params_; }

 private:
  ParameterList params_;
  AdamSettings settings_;
  std::vector<Eigen::MatrixXf> m_;
  std::vector<Eigen::MatrixXf> v_;
  int64_t steps_ = 0;
};

}  // namespace aprl
