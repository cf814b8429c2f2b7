#include "aprl/agent/dynamics_model.h"

namespace aprl {

DynamicsModel::DynamicsModel(int obs_dim, int action_dim, const AgentSettings& settings)
    : obs_dim_(obs_dim),
      action_dim_(action_dim),
      network_(
          MlpSpec{.inputs = obs_dim + action_dim,
                  .hidden = settings.dynamics_hidden,
                  .outputs = obs_dim,
                  .matmul = settings.network_matmul()},
          "dynamics"),
      adam_(network_.parameters(), AdamSettings{.learning_rate = static_cast<float>(settings.dynamics_lr)}) {}

void DynamicsModel::Reinitialize(Rng& init_rng) {
  network_.InitXavierUniform(init_rng);
  adam_.Reset();
}

void DynamicsModel::Forward(const ConstMatrixRef& obs, const ConstMatrixRef& action) {
  input_.resize(obs_dim_ + action_dim_, obs.cols());
  input_.topRows(obs_dim_) = obs;
  input_.bottomRows(action_dim_) = action;
  network_.Forward(input_, workspace_, nullptr);
}

float DynamicsModel::Update(const ConstMatrixRef& obs, const ConstMatrixRef& action,
                            const ConstMatrixRef& next_obs) {
  const float loss = Gradients(obs, action, next_obs);
  adam_.Step();
  return loss;
}

float DynamicsModel::Gradients(const ConstMatrixRef& obs, const ConstMatrixRef& action,
                               const ConstMatrixRef& next_obs) {
  Forward(obs, action);
  // ŝ' − s' = output − (s' − s): the network learns the change of the observation.
  residual_ = workspace_.output - (next_obs - obs);
  const float n = static_cast<float>(residual_.size());
  const float loss = residual_.squaredNorm() / n;
  residual_ *= 2.0f / n;
  network_.Backward(input_, residual_, workspace_, /*parameter_gradients=*/true);
  return loss;
}

void DynamicsModel::PredictionErrors(const ConstMatrixRef& obs, const ConstMatrixRef& action,
                                     const ConstMatrixRef& next_obs, Eigen::RowVectorXf& errors) {
  Forward(obs, action);
  residual_ = workspace_.output - (next_obs - obs);
  errors = residual_.array().square().colwise().mean();
}

void DynamicsModel::PredictionResiduals(const ConstMatrixRef& obs, const ConstMatrixRef& action,
                                        const ConstMatrixRef& next_obs, DynamicsWorkspace& ws) const {
  ws.input.resize(obs_dim_ + action_dim_, obs.cols());
  ws.input.topRows(obs_dim_) = obs;
  ws.input.bottomRows(action_dim_) = action;
  network_.Forward(ws.input, ws.mlp, nullptr);
  ws.residual = ws.mlp.output - (next_obs - obs);
}

Eigen::MatrixXf DynamicsModel::Predict(const ConstMatrixRef& obs, const ConstMatrixRef& action) {
  Forward(obs, action);
  return obs + workspace_.output;
}

}  // namespace aprl
