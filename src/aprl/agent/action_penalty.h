// A penalty on the actor's sampled actions, added to the actor loss: the hook through which the soft
// action limits of APRL (limits/) regularise the policy. The agent only needs its value and gradient.
#pragma once

#include <Eigen/Core>

namespace aprl {

class ActionPenalty {
 public:
  virtual ~ActionPenalty() = default;
  // penalty[j] = P(actions.col(j)) and gradient.col(j) = dP/da at that column (both resized here).
  virtual void Evaluate(const Eigen::MatrixXf& actions, Eigen::RowVectorXf& penalty,
                        Eigen::MatrixXf& gradient) const = 0;
};

}  // namespace aprl
