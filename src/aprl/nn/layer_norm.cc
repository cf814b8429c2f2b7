#include "aprl/nn/layer_norm.h"

#include <cmath>

namespace aprl {

LayerNorm::LayerNorm(int features, const std::string& name, float epsilon)
    : scale(name + ".scale", features, 1), bias(name + ".bias", features, 1), epsilon_(epsilon) {
  scale.value.setOnes();
}

void LayerNorm::Forward(const Eigen::MatrixXf& x, Eigen::MatrixXf& x_hat, Eigen::RowVectorXf& inv_std,
                        Eigen::MatrixXf& y) const {
  const Eigen::Index n = x.rows(), columns = x.cols();
  x_hat.resize(n, columns);
  inv_std.resize(columns);
  y.resize(n, columns);
  const auto gamma = scale.value.col(0).array();
  const auto beta = bias.value.col(0).array();
  for (Eigen::Index j = 0; j < columns; ++j) {
    const auto column = x.col(j).array();
    const float mean = column.mean();
    const float variance = (column - mean).square().mean();
    const float s = 1.0f / std::sqrt(variance + epsilon_);
    inv_std[j] = s;
    x_hat.col(j).array() = (column - mean) * s;
    y.col(j).array() = x_hat.col(j).array() * gamma + beta;
  }
}

void LayerNorm::Backward(const Eigen::MatrixXf& x_hat, const Eigen::RowVectorXf& inv_std,
                         const Eigen::MatrixXf& dy, Eigen::MatrixXf& dx, bool parameter_gradients) {
  const Eigen::Index columns = dy.cols();
  if (parameter_gradients) {
    scale.grad = (dy.array() * x_hat.array()).rowwise().sum().matrix();
    bias.grad = dy.rowwise().sum();
  }
  dx.resize(dy.rows(), columns);
  const auto gamma = scale.value.col(0).array();
  // Column-wise with no temporaries: dx may alias dy, and each element is read before it is written.
  for (Eigen::Index j = 0; j < columns; ++j) {
    const auto dy_j = dy.col(j).array();
    const auto x_hat_j = x_hat.col(j).array();
    const float mean_d = (dy_j * gamma).mean();
    const float mean_dx = (dy_j * gamma * x_hat_j).mean();
    dx.col(j).array() = inv_std[j] * (dy_j * gamma - mean_d - x_hat_j * mean_dx);
  }
}

}  // namespace aprl
