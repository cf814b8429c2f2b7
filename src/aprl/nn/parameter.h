// A trainable tensor: its value and the gradient of the current loss, both column-major float matrices.
// Vectors (biases, LayerNorm scales) are n × 1 matrices so every optimizer step treats all alike.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace aprl {

struct Parameter {
  Parameter(std::string name, int rows, int cols)
      : name(std::move(name)), value(Eigen::MatrixXf::Zero(rows, cols)), grad(Eigen::MatrixXf::Zero(rows, cols)) {}

  std::string name;       // unique inside its network, used in safetensors files ("0.weight")
  Eigen::MatrixXf value;
  Eigen::MatrixXf grad;
};

using ParameterList = std::vector<Parameter*>;

// sqrt of the sum of squared gradients of all `params` (the global norm for clipping).
float GlobalGradientNorm(const ParameterList& params);
// Multiplies every gradient by `factor`.
void ScaleGradients(const ParameterList& params, float factor);
// Clips gradients to a global norm of at most `max_norm` (no-op when max_norm <= 0); returns the norm before.
float ClipGradientsByGlobalNorm(const ParameterList& params, float max_norm);
// target ← tau·source + (1 − tau)·target for matching parameter lists (Polyak averaging).
void PolyakUpdate(const ParameterList& source, const ParameterList& target, float tau);
// target ← source for matching parameter lists.
void CopyValues(const ParameterList& source, const ParameterList& target);

}  // namespace aprl
