// Parameters to and from named tensors (safetensors), laid out as PyTorch expects them:
// a weight of shape [out, in] in row-major order, vectors of shape [n].
#pragma once

#include <string>

#include "aprl/nn/parameter.h"
#include "aprl/nn/safetensors.h"

namespace aprl {

// One tensor per parameter, named prefix + parameter name.
void AddTensors(const ParameterList& params, const std::string& prefix, TensorMap& tensors);
// The same for matrices that mirror `params` in shape (optimizer moments), named prefix + parameter name.
void AddTensors(const ParameterList& params, const std::vector<Eigen::MatrixXf>& values, const std::string& prefix,
                TensorMap& tensors);
// Sets every parameter from the tensor prefix + name; throws InputError naming a missing or misshapen tensor
// and `origin` (the file).
void ReadTensors(const TensorMap& tensors, const std::string& prefix, const ParameterList& params,
                 const std::string& origin);
// Into matrices that mirror `params` in shape.
void ReadTensors(const TensorMap& tensors, const std::string& prefix, const ParameterList& params,
                 std::vector<Eigen::MatrixXf>& values, const std::string& origin);

// A matrix as a tensor of shape [rows, cols] (or [rows] when it has one column), row-major.
Tensor ToTensor(const Eigen::MatrixXf& m);

}  // namespace aprl
