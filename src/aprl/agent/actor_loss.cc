#include "aprl/agent/actor_loss.h"

namespace aprl {

float ActorLoss::Gradients(Actor& actor, NormMode mode, const ConstMatrixRef& obs,
                           const Eigen::MatrixXf& noise, float alpha, const ActionValueGradient& critics,
                           const ActionPenalty* penalty, UpdateInfo& info) {
  const Eigen::Index b = obs.cols();
  const float inv_b = 1.0f / static_cast<float>(b);
  sample_.noise = noise;
  actor.Sample(obs, workspace_, sample_, mode);
  critics(obs, sample_.action, -inv_b, q_, d_action_);
  float penalty_mean = 0;
  if (penalty != nullptr) {
    observation_ = obs;
    penalty->EvaluateSampled(observation_, sample_.action, noise, penalty_, penalty_gradient_);
    d_action_ += inv_b * penalty_gradient_;
    penalty_mean = penalty_.mean();
  }
  d_log_prob_.setConstant(b, alpha * inv_b);
  actor.Gradients(obs, workspace_, sample_, d_action_, d_log_prob_);
  const float log_prob_mean = sample_.log_prob.mean();
  info.penalty = penalty_mean;
  info.entropy = -log_prob_mean;
  info.actor_loss = alpha * log_prob_mean - q_.mean() + penalty_mean;
  return info.actor_loss;
}

}  // namespace aprl
