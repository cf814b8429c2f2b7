// A penalty on the actor's sampled actions, added to the actor loss: the hook through which the soft
// action limits of APRL (limits/) regularise the policy. The agent only needs its value and gradient.
#pragma once

#include <Eigen/Core>

namespace aprl {

class ActionPenalty {
 public:
  virtual ~ActionPenalty() = default;
  // penalty[j] = P(s_j, a_j) for the columns of observations and actions, and gradient.col(j) = dP/da
  // there (both resized here). Soft limits ignore the observation; the safety critic needs it.
  virtual void Evaluate(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                        Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const = 0;
  // The same for actions the actor sampled as a = tanh(μ + σε) with ε = `noise` (action_dim × n), for a
  // penalty that compares them with another policy's sample under the same noise; by default Evaluate.
  virtual void EvaluateSampled(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                               const Eigen::MatrixXf& /*noise*/, Eigen::RowVectorXf& penalty,
                               Eigen::MatrixXf& gradient) const {
    Evaluate(observations, actions, penalty, gradient);
  }
};

}  // namespace aprl
