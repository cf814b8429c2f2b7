// What a critic step needs besides (s, a), for either learner's critics: the bootstrap inputs, with
// a' ~ π(s') already sampled.
#pragma once

#include <Eigen/Core>

#include "aprl/nn/linear.h"

namespace aprl {

struct CriticTargetInputs {
  ConstMatrixRef next_observation;
  ConstMatrixRef next_action;
  Eigen::Ref<const Eigen::RowVectorXf> next_log_prob;
  Eigen::Ref<const Eigen::RowVectorXf> reward;
  Eigen::Ref<const Eigen::RowVectorXf> mask;
  float temperature;  // α
};

}  // namespace aprl
