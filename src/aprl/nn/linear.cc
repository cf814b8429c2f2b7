#include "aprl/nn/linear.h"

namespace aprl {

Linear::Linear(int inputs, int outputs, const std::string& name)
    : weight(name + ".weight", outputs, inputs), bias(name + ".bias", outputs, 1) {}

void Linear::Forward(const ConstMatrixRef& x, Eigen::MatrixXf& y) const {
  // Starting from the bias and accumulating the product saves the product's zero fill and a bias pass.
  y.resize(outputs(), x.cols());
  for (Eigen::Index j = 0; j < y.cols(); ++j) y.col(j) = bias.value.col(0);
  y.noalias() += weight.value * x;
}

void Linear::ParameterGradients(const ConstMatrixRef& x, const ConstMatrixRef& dy) {
  weight.grad.noalias() = dy * x.transpose();
  bias.grad = dy.rowwise().sum();
}

void Linear::InputGradient(const ConstMatrixRef& dy, Eigen::MatrixXf& dx, int first, int count) const {
  dx.resize(count, dy.cols());
  dx.noalias() = weight.value.middleCols(first, count).transpose() * dy;
}

}  // namespace aprl
