// Fully connected layer y = W x + b on a batch of columns, with hand-written gradients.
// The input gradient can be limited to a band of input rows (the action part of a critic's input).
#pragma once

#include <Eigen/Core>

#include "aprl/nn/matmul_kernel.h"
#include "aprl/nn/parameter.h"

namespace aprl {

using ConstMatrixRef = Eigen::Ref<const Eigen::MatrixXf>;

class Linear {
 public:
  // `matmul` picks the library of the three products (the bias sum stays Eigen's).
  Linear(int inputs, int outputs, const std::string& name, MatmulKernel matmul = MatmulKernel::kEigen);

  // y = W x + b for every column of x (y is resized to outputs × columns).
  void Forward(const ConstMatrixRef& x, Eigen::MatrixXf& y) const;
  // Sets weight.grad = dy xᵀ and bias.grad = Σ_columns dy.
  void ParameterGradients(const ConstMatrixRef& x, const ConstMatrixRef& dy);
  // dx = W[:, first:first+count]ᵀ dy, the gradient for input rows [first, first + count).
  void InputGradient(const ConstMatrixRef& dy, Eigen::MatrixXf& dx, int first, int count) const;
  // Gradient for all input rows.
  void InputGradient(const ConstMatrixRef& dy, Eigen::MatrixXf& dx) const {
    InputGradient(dy, dx, 0, inputs());
  }

  int inputs() const { return static_cast<int>(weight.value.cols()); }
  int outputs() const { return static_cast<int>(weight.value.rows()); }

  Parameter weight;  // outputs × inputs
  Parameter bias;    // outputs × 1

 private:
  bool OnOneDnn() const { return matmul_ != MatmulKernel::kEigen; }
  bool Bf16() const { return matmul_ == MatmulKernel::kOneDnnBf16; }

  MatmulKernel matmul_;
};

}  // namespace aprl
