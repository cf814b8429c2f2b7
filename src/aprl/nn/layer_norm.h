// Layer normalisation over the features of each column, with a learnable scale and bias.
// Forward keeps the normalised input and 1/σ per column, which is all the backward pass needs.
#pragma once

#include <Eigen/Core>

#include "aprl/nn/parameter.h"

namespace aprl {

class LayerNorm {
 public:
  LayerNorm(int features, const std::string& name, float epsilon = 1e-6f);

  // y = scale ⊙ (x − mean) / sqrt(var + ε) + bias per column; x_hat and inv_std are kept for Backward.
  // y may alias x.
  void Forward(const Eigen::MatrixXf& x, Eigen::MatrixXf& x_hat, Eigen::RowVectorXf& inv_std,
               Eigen::MatrixXf& y) const;
  // dx from dy; sets scale.grad and bias.grad when parameter_gradients. dx may alias dy.
  void Backward(const Eigen::MatrixXf& x_hat, const Eigen::RowVectorXf& inv_std, const Eigen::MatrixXf& dy,
                Eigen::MatrixXf& dx, bool parameter_gradients);

  Parameter scale;  // features × 1, initialised to 1
  Parameter bias;   // features × 1, initialised to 0

 private:
  float epsilon_;
};

}  // namespace aprl
