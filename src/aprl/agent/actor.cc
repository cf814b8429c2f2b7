#include "aprl/agent/actor.h"

#include <numbers>

namespace aprl {

Actor::Actor(int obs_dim, int action_dim, const ActorSpec& spec)
    : action_dim_(action_dim),
      network_(MlpSpec{.inputs = obs_dim,
                       .hidden = spec.hidden,
                       .outputs = 2 * action_dim,
                       .batch_renorm = spec.batch_renorm,
                       .renorm = spec.renorm,
                       .matmul = spec.matmul},
               "actor"),
      adam_(network_.parameters(),
            AdamSettings{.learning_rate = spec.learning_rate, .beta1 = spec.adam_beta1}) {}

void Actor::Reinitialize(Rng& init_rng) {
  network_.InitOrthogonal(std::numbers::sqrt2_v<float>, init_rng);
  adam_.Reset();
}

void Actor::Sample(const ConstMatrixRef& obs, MlpWorkspace& ws, TanhGaussianSample& sample,
                   NormMode mode) const {
  network_.Forward(obs, ws, nullptr, mode);
  EvaluateTanhGaussian(ws.output, sample);
}

Eigen::VectorXf Actor::SampleAction(const Eigen::VectorXf& obs, Rng& rng, MlpWorkspace& ws,
                                    TanhGaussianSample& sample) const {
  sample.noise.resize(action_dim_, 1);
  rng.FillNormal(sample.noise.data(), action_dim_);
  Sample(obs, ws, sample);
  return sample.action.col(0);
}

Eigen::MatrixXf Actor::DeterministicAction(const ConstMatrixRef& obs, MlpWorkspace& ws) const {
  network_.Forward(obs, ws, nullptr);
  return aprl::DeterministicAction(ws.output);
}

void Actor::Gradients(const ConstMatrixRef& obs, MlpWorkspace& ws, const TanhGaussianSample& sample,
                      const Eigen::MatrixXf& d_action, const Eigen::RowVectorXf& d_log_prob) {
  TanhGaussianBackward(ws.output, sample, d_action, d_log_prob, d_head_);
  network_.Backward(obs, d_head_, ws, /*parameter_gradients=*/true);
}

void Actor::Step(const MlpWorkspace& ws) {
  adam_.Step();
  network_.UpdateStatistics(ws);
}

}  // namespace aprl
