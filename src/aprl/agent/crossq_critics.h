// The CrossQ critics (spec/crossq.md): K critics BatchRenorm(input) → (Linear → ReLU → BatchRenorm) × 2 →
// Linear, no target networks, one Adam each; every step is one joint pass over [(s, a); (s', a')].
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "aprl/agent/agent_settings.h"
#include "aprl/agent/critic_ensemble.h"
#include "aprl/core/random.h"
#include "aprl/nn/adam.h"
#include "aprl/nn/mlp.h"

namespace aprl {

// The batch renormalisation of every CrossQ network, from the [crossq] settings.
BatchRenormSettings RenormSettings(const CrossqSettings& settings);

class CrossqCritics {
 public:
  CrossqCritics(int obs_dim, int action_dim, const AgentSettings& settings);

  // Orthogonal (gain √2) weights from init_rng, fresh normalisation statistics, optimizers reset.
  void Reinitialize(Rng& init_rng);
  // One critic step: each critic once in training mode over the joint batch [(s, a); (s', a')], so its
  // batch statistics cover both; y = r + γ m (min_k Q_k(s', a') − α log π(a'|s')) from the second half,
  // held constant; L = 0.5 Σ_k mean_b (Q_k(s, a) − y)²; Adam on each critic, then its running statistics
  // follow the batch's. Returns L.
  float Update(const ConstMatrixRef& observation, const ConstMatrixRef& action,
               const CriticTargetInputs& target);
  // The loss of Update with every critic's parameter gradients, no step.
  float Gradients(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                  const CriticTargetInputs& target);
  // Adam on each critic and its running statistics from the last Gradients.
  void ApplyGradients();
  // q = mean_k Q_k(s, a) with the running statistics (the critics frozen, as the actor's loss sees them),
  // and d_action = d(scale · Σ_b q_b)/da. Parameter gradients are not computed.
  void MeanValueAndActionGradient(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                                  float scale, Eigen::RowVectorXf& q, Eigen::MatrixXf& d_action);

  int size() const { return static_cast<int>(members_.size()); }
  Mlp& critic(int k) { return members_[k]->critic; }
  Adam& optimizer(int k) { return members_[k]->adam; }
  // Q_k(s, a) of the joint pass of the last Gradients: its first half, then Q_k(s', a').
  const Eigen::MatrixXf& last_joint_output(int k) const { return members_[k]->workspace.output; }
  float last_q_mean() const { return last_q_mean_; }
  float last_gradient_norm() const { return last_gradient_norm_; }

 private:
  struct Member {
    Member(const MlpSpec& spec, int index, const AdamSettings& adam_settings);
    Mlp critic;
    Adam adam;
    MlpWorkspace workspace;        // the joint pass (2 × batch columns)
    MlpWorkspace value_workspace;  // the actor's loss (batch columns), kept apart so neither resizes
    Eigen::MatrixXf d_q, d_value;
    double squared_error = 0;
  };

  int obs_dim_, action_dim_, threads_;
  float discount_;
  std::vector<std::unique_ptr<Member>> members_;
  ParameterList all_parameters_;  // every member's parameters, for the gradient norm
  Eigen::MatrixXf input_;         // [s; a] in the first half of the columns, [s'; a'] in the second
  Eigen::MatrixXf value_input_;   // [s; a] of the actor's loss
  Eigen::RowVectorXf min_next_, y_;
  float last_q_mean_ = 0, last_gradient_norm_ = 0;
};

}  // namespace aprl
