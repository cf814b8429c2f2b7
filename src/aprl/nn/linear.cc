#include "aprl/nn/linear.h"

#include <stdexcept>

#include "aprl/nn/onednn_matmul.h"

namespace aprl {

Linear::Linear(int inputs, int outputs, const std::string& name, MatmulKernel matmul)
    : weight(name + ".weight", outputs, inputs), bias(name + ".bias", outputs, 1), matmul_(matmul) {}

void Linear::Forward(const ConstMatrixRef& x, Eigen::MatrixXf& y) const {
  // Eigen does not check sizes in a release build: an input of the wrong size would be read in part.
  if (x.rows() != inputs()) {
    throw std::invalid_argument(weight.name + ": input of " + std::to_string(x.rows()) + " rows, expected " +
                                std::to_string(inputs()));
  }
  if (OnOneDnn()) {
    OneDnnMultiply(weight.value, false, x, false, bias.value.data(), Bf16(), y);
    return;
  }
  // Starting from the bias and accumulating the product saves the product's zero fill and a bias pass.
  y.resize(outputs(), x.cols());
  for (Eigen::Index j = 0; j < y.cols(); ++j) y.col(j) = bias.value.col(0);
  y.noalias() += weight.value * x;
}

void Linear::ParameterGradients(const ConstMatrixRef& x, const ConstMatrixRef& dy) {
  if (OnOneDnn()) {
    OneDnnMultiply(dy, false, x, true, nullptr, Bf16(), weight.grad);
  } else {
    weight.grad.noalias() = dy * x.transpose();
  }
  bias.grad = dy.rowwise().sum();
}

void Linear::InputGradient(const ConstMatrixRef& dy, Eigen::MatrixXf& dx, int first, int count) const {
  if (OnOneDnn()) {
    OneDnnMultiply(weight.value.middleCols(first, count), true, dy, false, nullptr, Bf16(), dx);
    return;
  }
  dx.resize(count, dy.cols());
  dx.noalias() = weight.value.middleCols(first, count).transpose() * dy;
}

}  // namespace aprl
