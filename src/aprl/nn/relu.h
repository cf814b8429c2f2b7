// ReLU in place; the backward pass reads the activated output (positive where the input was).
#pragma once

#include <Eigen/Core>

namespace aprl {

// x ← max(x, 0).
inline void ReluForward(Eigen::MatrixXf& x) { x = x.cwiseMax(0.0f); }
// dy ← dy where y > 0, else 0 (y is the ReLU output).
inline void ReluBackward(const Eigen::MatrixXf& y, Eigen::MatrixXf& dy) {
  dy = (y.array() > 0.0f).select(dy, 0.0f);
}

}  // namespace aprl
