#include "aprl/nn/mlp.h"

#include <stdexcept>

#include "aprl/nn/init.h"
#include "aprl/nn/relu.h"

namespace aprl {

Mlp::Mlp(const MlpSpec& spec, const std::string& name) : spec_(spec) {
  if (spec.inputs <= 0 || spec.outputs <= 0) throw std::invalid_argument("Mlp needs inputs and outputs");
  int width = spec.inputs;
  const size_t blocks = spec.hidden.size();
  linears_.reserve(blocks + 1);
  norms_.reserve(blocks);
  for (size_t i = 0; i < blocks; ++i) {
    linears_.emplace_back(width, spec.hidden[i], name + "." + std::to_string(i));
    if (spec.layer_norm) norms_.emplace_back(spec.hidden[i], name + "." + std::to_string(i) + ".norm");
    width = spec.hidden[i];
  }
  linears_.emplace_back(width, spec.outputs, name + "." + std::to_string(blocks));
  if (spec.dropout > 0) dropout_ = std::make_unique<Dropout>(spec.dropout);
  for (size_t i = 0; i <= blocks; ++i) {
    parameters_.push_back(&linears_[i].weight);
    parameters_.push_back(&linears_[i].bias);
    if (i < norms_.size()) {
      parameters_.push_back(&norms_[i].scale);
      parameters_.push_back(&norms_[i].bias);
    }
  }
}

void Mlp::Forward(const ConstMatrixRef& x, MlpWorkspace& ws, Rng* dropout_rng) const {
  const size_t blocks = spec_.hidden.size();
  ws.hidden.resize(blocks);
  ws.mask.resize(blocks);
  ws.x_hat.resize(blocks);
  ws.inv_std.resize(blocks);
  for (size_t i = 0; i < blocks; ++i) {
    Eigen::MatrixXf& h = ws.hidden[i];
    if (i == 0) {
      linears_[i].Forward(x, h);
    } else {
      linears_[i].Forward(ws.hidden[i - 1], h);
    }
    if (dropout_) {
      if (dropout_rng == nullptr) throw std::logic_error("Mlp with dropout needs a generator");
      dropout_->Forward(h, ws.mask[i], *dropout_rng);
    }
    if (spec_.layer_norm) norms_[i].Forward(h, ws.x_hat[i], ws.inv_std[i], h);
    ReluForward(h);
  }
  linears_[blocks].Forward(blocks == 0 ? x : ConstMatrixRef(ws.hidden[blocks - 1]), ws.output);
}

void Mlp::Backward(const ConstMatrixRef& x, const Eigen::MatrixXf& d_output, MlpWorkspace& ws,
                   bool parameter_gradients, int input_first, int input_rows) {
  const size_t blocks = spec_.hidden.size();
  const Eigen::MatrixXf* d = &d_output;
  for (size_t layer = blocks + 1; layer-- > 0;) {
    const ConstMatrixRef layer_input = layer == 0 ? x : ConstMatrixRef(ws.hidden[layer - 1]);
    if (parameter_gradients) linears_[layer].ParameterGradients(layer_input, *d);
    if (layer == 0) {
      if (input_rows > 0) linears_[0].InputGradient(*d, ws.input_grad, input_first, input_rows);
      break;
    }
    linears_[layer].InputGradient(*d, ws.grad_next);
    std::swap(ws.grad, ws.grad_next);
    // Back through block layer - 1: ReLU, LayerNorm, Dropout.
    const size_t b = layer - 1;
    ReluBackward(ws.hidden[b], ws.grad);
    if (spec_.layer_norm) norms_[b].Backward(ws.x_hat[b], ws.inv_std[b], ws.grad, ws.grad, parameter_gradients);
    if (dropout_) dropout_->Backward(ws.grad, ws.mask[b]);
    d = &ws.grad;
  }
}

void Mlp::ResetNormalization() {
  for (auto& norm : norms_) {
    norm.scale.value.setOnes();
    norm.bias.value.setZero();
  }
  for (auto& linear : linears_) linear.bias.value.setZero();
}

void Mlp::InitOrthogonal(float gain, Rng& rng) {
  for (auto& linear : linears_) aprl::InitOrthogonal(linear.weight.value, gain, rng);
  ResetNormalization();
}

void Mlp::InitXavierUniform(Rng& rng) {
  for (auto& linear : linears_) aprl::InitXavierUniform(linear.weight.value, rng);
  ResetNormalization();
}

int64_t Mlp::parameter_count() const {
  int64_t n = 0;
  for (const Parameter* p : parameters_) n += p->value.size();
  return n;
}

}  // namespace aprl
