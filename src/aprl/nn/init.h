// Weight initialisers of the released networks: orthogonal with a gain (actor, critics) and
// Xavier-uniform (dynamics model). Biases are zeroed by the callers.
#pragma once

#include <Eigen/Core>

#include "aprl/core/random.h"

namespace aprl {

// W ← gain · (a random matrix with orthonormal rows or columns, whichever are fewer).
void InitOrthogonal(Eigen::MatrixXf& w, float gain, Rng& rng);
// W ~ U[−l, l] with l = sqrt(6 / (fan_in + fan_out)).
void InitXavierUniform(Eigen::MatrixXf& w, Rng& rng);

}  // namespace aprl
