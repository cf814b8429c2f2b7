// A batch of transitions as the networks consume it: one column per transition (features × batch).
#pragma once

#include <Eigen/Core>

namespace aprl {

struct TransitionBatch {
  Eigen::MatrixXf observation;       // obs_dim × n
  Eigen::MatrixXf action;            // action_dim × n, the executed action in [-1, 1]
  Eigen::RowVectorXf reward;         // 1 × n
  Eigen::RowVectorXf mask;           // 1 × n: 0 where the episode terminated (fall), else 1
  Eigen::MatrixXf next_observation;  // obs_dim × n

  // Resizes every member for n transitions (no allocation when the sizes do not change).
  void Resize(int obs_dim, int action_dim, int n) {
    observation.resize(obs_dim, n);
    action.resize(action_dim, n);
    reward.resize(n);
    mask.resize(n);
    next_observation.resize(obs_dim, n);
  }
  int size() const { return static_cast<int>(reward.size()); }
};

}  // namespace aprl
