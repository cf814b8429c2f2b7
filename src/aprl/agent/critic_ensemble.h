// The DroQ critic ensemble: K critics Linear → Dropout → LayerNorm → ReLU (twice) → Linear, their
// target copies with Polyak averaging, one Adam each; the members run in parallel, one per thread.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "aprl/agent/agent_settings.h"
#include "aprl/agent/critic_target.h"
#include "aprl/core/random.h"
#include "aprl/nn/adam.h"
#include "aprl/nn/mlp.h"

namespace aprl {

class CriticEnsemble {
 public:
  CriticEnsemble(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed);

  // Orthogonal (gain √2) weights from init_rng, targets copied, optimizers reset.
  void Reinitialize(Rng& init_rng);
  // One critic step: y = r + γ m (min_k Q'_k(s', a') − α log π(a'|s')); L = mean_{k,b} (Q_k(s, a) − y)²;
  // global-norm clip, Adam, then Polyak on the targets. Returns L.
  float Update(const ConstMatrixRef& observation, const ConstMatrixRef& action,
               const CriticTargetInputs& target);
  // The loss of Update with every critic's parameter gradients, no step.
  float Gradients(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                  const CriticTargetInputs& target);
  // Clip by the ensemble's global norm, Adam on each critic, Polyak on each target.
  void ApplyGradients();
  // q = mean_k Q_k(s, a) (with dropout, as in training), and d_action = d(scale · Σ_b q_b)/da.
  // Parameter gradients are not computed.
  void MeanValueAndActionGradient(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                                  float scale, Eigen::RowVectorXf& q, Eigen::MatrixXf& d_action);

  int size() const { return static_cast<int>(members_.size()); }
  Mlp& critic(int k) { return members_[k]->critic; }
  Mlp& target(int k) { return members_[k]->target; }
  Adam& optimizer(int k) { return members_[k]->adam; }
  Rng& dropout_rng(int k) { return members_[k]->dropout_rng; }
  float last_q_mean() const { return last_q_mean_; }
  float last_gradient_norm() const { return last_gradient_norm_; }

 private:
  struct Member {
    Member(const MlpSpec& spec, int index, const AdamSettings& adam_settings, uint64_t seed);
    Mlp critic;
    Mlp target;
    Adam adam;
    Rng dropout_rng;  // every dropout mask of this member (critic, target and actor-loss calls)
    MlpWorkspace workspace;
    MlpWorkspace target_workspace;
    Eigen::MatrixXf d_q;
    double squared_error = 0;
  };
  void StackInputs(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                   Eigen::MatrixXf& input) const;

  int obs_dim_, action_dim_, threads_;
  float discount_, tau_, grad_clip_;
  std::vector<std::unique_ptr<Member>> members_;
  ParameterList all_parameters_;  // every member's critic parameters, for the global norm
  Eigen::MatrixXf input_, target_input_;
  Eigen::RowVectorXf min_target_, y_;
  float last_q_mean_ = 0, last_gradient_norm_ = 0;
};

}  // namespace aprl
