// The SAC actor: obs → 256 → ReLU → 256 → ReLU → (mean, log-std) of a tanh-Gaussian, with its Adam; with
// batch renormalisation (CrossQ) on the input and after each hidden ReLU. Sampling writes into caller-owned
// workspaces so several batches can be sampled in parallel.
#pragma once

#include <Eigen/Core>

#include "aprl/agent/agent_settings.h"
#include "aprl/nn/adam.h"
#include "aprl/nn/mlp.h"
#include "aprl/nn/tanh_gaussian.h"

namespace aprl {

struct ActorSpec {
  std::vector<int> hidden = {256, 256};  // layer widths
  float learning_rate = 3e-4f;
  float adam_beta1 = 0.9f;
  bool batch_renorm = false;  // CrossQ's actor
  BatchRenormSettings renorm{};
  MatmulKernel matmul = MatmulKernel::kEigen;
};

class Actor {
 public:
  Actor(int obs_dim, int action_dim, const ActorSpec& spec);

  // Orthogonal (gain √2) weights from init_rng; fresh normalisation statistics; optimizer reset.
  void Reinitialize(Rng& init_rng);
  // Reparameterised samples for the columns of obs with the noise already in sample.noise. `mode` kEval
  // (acting, targets) normalises with the running statistics, kTraining (the actor's own loss) with the
  // batch's; the same without batch renormalisation.
  void Sample(const ConstMatrixRef& obs, MlpWorkspace& ws, TanhGaussianSample& sample,
              NormMode mode = NormMode::kEval) const;
  // One exploratory action for the single observation `obs`, its noise drawn from `rng` (the acting
  // path: the agent's and the real-time control thread's).
  Eigen::VectorXf SampleAction(const Eigen::VectorXf& obs, Rng& rng, MlpWorkspace& ws,
                               TanhGaussianSample& sample) const;
  // tanh(μ(obs)) for the columns of obs.
  Eigen::MatrixXf DeterministicAction(const ConstMatrixRef& obs, MlpWorkspace& ws) const;
  // Parameter gradients from d loss / d action and d loss / d log π of the last Sample(obs, ws, sample).
  void Gradients(const ConstMatrixRef& obs, MlpWorkspace& ws, const TanhGaussianSample& sample,
                 const Eigen::MatrixXf& d_action, const Eigen::RowVectorXf& d_log_prob);
  // One Adam step from the current gradients; with batch renormalisation the running statistics then
  // follow those of the kTraining pass in `ws`.
  void Step(const MlpWorkspace& ws);

  Mlp& network() { return network_; }
  const Mlp& network() const { return network_; }
  Adam& optimizer() { return adam_; }
  int action_dim() const { return action_dim_; }

 private:
  int action_dim_;
  Mlp network_;
  Adam adam_;
  Eigen::MatrixXf d_head_;
};

}  // namespace aprl
