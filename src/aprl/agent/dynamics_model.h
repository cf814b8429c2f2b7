// The learned dynamics model whose prediction error drives APRL's soft limits: ŝ' = s + f(s, a),
// an MLP (256-256 ReLU, Xavier-uniform) trained with the mean squared error over batch and dimensions.
#pragma once

#include <Eigen/Core>

#include "aprl/agent/agent_settings.h"
#include "aprl/core/random.h"
#include "aprl/nn/adam.h"
#include "aprl/nn/mlp.h"

namespace aprl {

// The buffers of a prediction made outside the learner (the surprise signal of limits/): predictions of
// other batch sizes then never resize the model's own training buffers, and the model stays unchanged.
struct DynamicsWorkspace {
  Eigen::MatrixXf input;  // [s; a] per column
  MlpWorkspace mlp;
  Eigen::MatrixXf residual;  // ŝ' − s' per column
};

class DynamicsModel {
 public:
  DynamicsModel(int obs_dim, int action_dim, const AgentSettings& settings);

  // Xavier-uniform weights from init_rng; optimizer reset.
  void Reinitialize(Rng& init_rng);
  // One Adam step on mean_{b,d} (ŝ' − s')²; returns that loss (before the step).
  float Update(const ConstMatrixRef& obs, const ConstMatrixRef& action, const ConstMatrixRef& next_obs);
  // The loss mean_{b,d} (ŝ' − s')² with its parameter gradients, no step.
  float Gradients(const ConstMatrixRef& obs, const ConstMatrixRef& action, const ConstMatrixRef& next_obs);
  // errors[b] = mean_d (ŝ'_b − s'_b)² of each transition: the surprise signal of APRL.
  void PredictionErrors(const ConstMatrixRef& obs, const ConstMatrixRef& action,
                        const ConstMatrixRef& next_obs, Eigen::RowVectorXf& errors);
  // ws.residual = ŝ' − s' of the columns, computed in `ws` only; no allocation once `ws` has these sizes.
  void PredictionResiduals(const ConstMatrixRef& obs, const ConstMatrixRef& action,
                           const ConstMatrixRef& next_obs, DynamicsWorkspace& ws) const;
  // The predicted next observations of the columns.
  Eigen::MatrixXf Predict(const ConstMatrixRef& obs, const ConstMatrixRef& action);

  Mlp& network() { return network_; }
  Adam& optimizer() { return adam_; }

 private:
  void Forward(const ConstMatrixRef& obs, const ConstMatrixRef& action);

  int obs_dim_, action_dim_;
  Mlp network_;
  Adam adam_;
  MlpWorkspace workspace_;
  Eigen::MatrixXf input_, residual_;
};

}  // namespace aprl
