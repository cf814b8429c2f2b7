// A test-only control task: swinging up and balancing a pendulum (torque-limited, 200 steps per episode).
// Observation (cos θ, sin θ, θ̇), action a ∈ [−1, 1] scaled to a torque of 2a; reward −(θ² + 0.1 θ̇² + 0.001 u²).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "aprl/core/random.h"

namespace aprl::testing {

class Pendulum {
 public:
  static constexpr int kObsDim = 3;
  static constexpr int kActionDim = 1;
  static constexpr int kEpisodeSteps = 200;

  explicit Pendulum(uint64_t seed) : rng_(seed, "pendulum") {}

  Eigen::VectorXf Reset() {
    theta_ = rng_.Uniform(-std::numbers::pi, std::numbers::pi);
    theta_dot_ = rng_.Uniform(-1.0, 1.0);
    steps_ = 0;
    return Observation();
  }

  // Returns the reward; done() tells when the episode (a time limit, not a terminal state) is over.
  double Step(float action) {
    const double u = 2.0 * std::clamp(static_cast<double>(action), -1.0, 1.0);
    const double angle = std::remainder(theta_, 2.0 * std::numbers::pi);
    const double reward = -(angle * angle + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u);
    // Point mass 1 kg on a 1 m rod, g = 10, semi-implicit Euler with dt = 0.05, speed limited to 8 rad/s.
    const double dt = 0.05;
    theta_dot_ = std::clamp(theta_dot_ + (15.0 * std::sin(theta_) + 3.0 * u) * dt, -8.0, 8.0);
    theta_ += theta_dot_ * dt;
    ++steps_;
    return reward;
  }

  bool done() const { return steps_ >= kEpisodeSteps; }

  Eigen::VectorXf Observation() const {
    Eigen::VectorXf obs(kObsDim);
    obs << static_cast<float>(std::cos(theta_)), static_cast<float>(std::sin(theta_)), static_cast<float>(theta_dot_);
    return obs;
  }

 private:
  Rng rng_;
  double theta_ = 0, theta_dot_ = 0;
  int steps_ = 0;
};

}  // namespace aprl::testing
