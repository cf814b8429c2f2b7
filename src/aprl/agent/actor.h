// The SAC actor: obs → 256 → ReLU → 256 → ReLU → (mean, log-std) of a tanh-Gaussian, with its Adam.
// Sampling writes into caller-owned workspaces so several batches can be sampled in parallel.
#pragma once

#include <Eigen/Core>

#include "aprl/agent/agent_settings.h"
#include "aprl/nn/adam.h"
#include "aprl/nn/mlp.h"
#include "aprl/nn/tanh_gaussian.h"

namespace aprl {

class Actor {
 public:
  Actor(int obs_dim, int action_dim, const AgentSettings& settings);

  // Orthogonal (gain √2) weights from init_rng; optimizer reset.
  void Reinitialize(Rng& init_rng);
  // Reparameterised samples for the columns of obs with the noise already in sample.noise.
  void Sample(const ConstMatrixRef& obs, MlpWorkspace& ws, TanhGaussianSample& sample) const;
  // One exploratory action for the single observation `obs`, its noise drawn from `rng` (the acting
  // path: the agent's and the real-time control thread's).
  Eigen::VectorXf SampleAction(const Eigen::VectorXf& obs, Rng& rng, MlpWorkspace& ws,
                               TanhGaussianSample& sample) const;
  // tanh(μ(obs)) for the columns of obs.
  Eigen::MatrixXf DeterministicAction(const ConstMatrixRef& obs, MlpWorkspace& ws) const;
  // Parameter gradients from d loss / d action and d loss / d log π of the last Sample(obs, ws, sample).
  void Gradients(const ConstMatrixRef& obs, MlpWorkspace& ws, const TanhGaussianSample& sample,
                 const Eigen::MatrixXf& d_action, const Eigen::RowVectorXf& d_log_prob);
  // One Adam step from the current gradients.
  void Step() { adam_.Step(); }

  Mlp& network() { return network_; }
  Adam& optimizer() { return adam_; }
  int action_dim() const { return action_dim_; }

 private:
  int action_dim_;
  Mlp network_;
  Adam adam_;
  Eigen::MatrixXf d_head_;
};

}  // namespace aprl
