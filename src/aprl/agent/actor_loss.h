// The SAC actor loss that both learners minimise, L = mean_b [α log π(ã|s) − mean_k Q_k(s, ã) + P(ã)] with
// the critics and α frozen, and its gradients in the actor's parameters; the learner steps the actor.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "aprl/agent/action_penalty.h"
#include "aprl/agent/actor.h"
#include "aprl/agent/agent.h"

namespace aprl {

// The critics as the actor's loss sees them: q = mean_k Q_k(s, a) and d_action = d(scale · Σ_b q_b) / da,
// no parameter gradients.
using ActionValueGradient =
    std::function<void(const ConstMatrixRef& observation, const ConstMatrixRef& action, float scale,
                       Eigen::RowVectorXf& q, Eigen::MatrixXf& d_action)>;

class ActorLoss {
 public:
  // The loss on obs with the policy noise `noise` (action_dim × n) and the actor sampled in `mode`; sets the
  // actor's parameter gradients and fills info's actor_loss, penalty and entropy. `penalty` may be null.
  float Gradients(Actor& actor, NormMode mode, const ConstMatrixRef& obs, const Eigen::MatrixXf& noise,
                  float alpha, const ActionValueGradient& critics, const ActionPenalty* penalty,
                  UpdateInfo& info);
  // The actor's activations of the last Gradients (for Actor::Step's statistics).
  const MlpWorkspace& workspace() const { return workspace_; }

 private:
  MlpWorkspace workspace_;
  TanhGaussianSample sample_;
  Eigen::RowVectorXf q_, penalty_, d_log_prob_;
  Eigen::MatrixXf d_action_, penalty_gradient_, observation_;
};

}  // namespace aprl
