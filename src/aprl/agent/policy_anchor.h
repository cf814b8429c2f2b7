// The pull of a fine-tuning actor towards the policy it started from, P(s, a) = w · ‖a − a₀(s)‖², added to
// the actor loss beside the soft limit's penalty: the actor may not follow the critics far from the gait it
// already has while they are still wrong about the new dynamics. a₀ is the start policy's sample under the
// same noise, tanh(μ₀ + σ₀ε), so its spread is held at the start's too and the entropy target stays met
// (against the deterministic tanh μ₀, the one Evaluate without noise uses, it would shrink σ).
#pragma once

#include <Eigen/Core>

#include "aprl/agent/action_penalty.h"
#include "aprl/agent/actor.h"

namespace aprl {

class PolicyAnchor : public ActionPenalty {
 public:
  // `start` (not owned, outlives this) is the actor as fine-tuning began; `weight` is w > 0.
  PolicyAnchor(const Actor* start, float weight) : start_(start), weight_(weight) {}

  void Evaluate(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const override;
  void EvaluateSampled(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                       const Eigen::MatrixXf& noise, Eigen::RowVectorXf& penalty,
                       Eigen::MatrixXf& gradient) const override;

 private:
  // P and dP/da against the target actions `start`.
  void Pull(const Eigen::MatrixXf& actions, const Eigen::MatrixXf& start, Eigen::RowVectorXf& penalty,
            Eigen::MatrixXf& gradient) const;

  const Actor* start_;
  float weight_;
  mutable MlpWorkspace workspace_;  // the start actor's activations and sample, reused across calls
  mutable TanhGaussianSample sample_;
};

}  // namespace aprl
