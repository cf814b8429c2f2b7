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
  renorms_.reserve(spec.batch_renorm ? blocks + 1 : 0);
  if (spec.batch_renorm) renorms_.emplace_back(spec.inputs, name + ".input_renorm", spec.renorm);
  for (size_t i = 0; i < blocks; ++i) {
    linears_.emplace_back(width, spec.hidden[i], name + "." + std::to_string(i), spec.matmul);
    if (spec.layer_norm) norms_.emplace_back(spec.hidden[i], name + "." + std::to_string(i) + ".norm");
    if (spec.batch_renorm)
      renorms_.emplace_back(spec.hidden[i], name + "." + std::to_string(i) + ".renorm", spec.renorm);
    width = spec.hidden[i];
  }
  linears_.emplace_back(width, spec.outputs, name + "." + std::to_string(blocks), spec.matmul);
  if (spec.dropout > 0) dropout_ = std::make_unique<Dropout>(spec.dropout);
  // In the order of the computation, so a user rebuilding the network reads the files in order.
  auto add_renorm = [this](size_t k) {
    if (k >= renorms_.size()) return;
    parameters_.push_back(&renorms_[k].weight);
    parameters_.push_back(&renorms_[k].bias);
    statistics_.push_back(&renorms_[k].running_mean);
    statistics_.push_back(&renorms_[k].running_var);
  };
  add_renorm(0);
  for (size_t i = 0; i <= blocks; ++i) {
    parameters_.push_back(&linears_[i].weight);
    parameters_.push_back(&linears_[i].bias);
    if (i < norms_.size()) {
      parameters_.push_back(&norms_[i].scale);
      parameters_.push_back(&norms_[i].bias);
    }
    add_renorm(i + 1);
  }
}

void Mlp::Renormalize(size_t k, const ConstMatrixRef& x, MlpWorkspace& ws, Eigen::MatrixXf& y) const {
  if (ws.mode == NormMode::kTraining) {
    renorms_[k].ForwardTraining(x, ws.renorm[k], y);
  } else {
    renorms_[k].ForwardEval(x, y);
  }
}

void Mlp::RenormalizeBackward(size_t k, MlpWorkspace& ws, Eigen::MatrixXf& d, bool parameter_gradients) {
  if (ws.mode == NormMode::kTraining) {
    renorms_[k].Backward(ws.renorm[k], d, d, parameter_gradients);
    return;
  }
  // With the running statistics the layer is a fixed affine map per feature.
  if (parameter_gradients) throw std::logic_error("Mlp: parameter gradients need a kTraining forward pass");
  const BatchRenorm& r = renorms_[k];
  // An expression evaluated per column: the layers differ in width, so a stored vector would reallocate.
  const auto scale =
      r.weight.value.col(0).array() * (r.running_var.value.col(0).array() + r.settings().epsilon).rsqrt();
  for (Eigen::Index j = 0; j < d.cols(); ++j) d.col(j).array() *= scale;
}

void Mlp::Forward(const ConstMatrixRef& x, MlpWorkspace& ws, Rng* dropout_rng, NormMode mode) const {
  const size_t blocks = spec_.hidden.size();
  const bool renorm = spec_.batch_renorm;
  ws.mode = mode;
  ws.hidden.resize(blocks);
  ws.mask.resize(blocks);
  ws.x_hat.resize(blocks);
  ws.inv_std.resize(blocks);
  ws.activated.resize(renorm ? blocks : 0);
  ws.renorm.resize(renorms_.size());
  if (renorm) Renormalize(0, x, ws, ws.normalized_input);
  const ConstMatrixRef input = renorm ? ConstMatrixRef(ws.normalized_input) : x;
  for (size_t i = 0; i < blocks; ++i) {
    // With batch renormalisation the ReLU output is kept apart for the backward pass.
    Eigen::MatrixXf& h = renorm ? ws.activated[i] : ws.hidden[i];
    linears_[i].Forward(i == 0 ? input : ConstMatrixRef(ws.hidden[i - 1]), h);
    if (dropout_) {
      if (dropout_rng == nullptr) throw std::logic_error("Mlp with dropout needs a generator");
      dropout_->Forward(h, ws.mask[i], *dropout_rng);
    }
    if (spec_.layer_norm) norms_[i].Forward(h, ws.x_hat[i], ws.inv_std[i], h);
    ReluForward(h);
    if (renorm) Renormalize(i + 1, h, ws, ws.hidden[i]);
  }
  linears_[blocks].Forward(blocks == 0 ? input : ConstMatrixRef(ws.hidden[blocks - 1]), ws.output);
}

void Mlp::Backward(const ConstMatrixRef& x, const Eigen::MatrixXf& d_output, MlpWorkspace& ws,
                   bool parameter_gradients, int input_first, int input_rows) {
  const size_t blocks = spec_.hidden.size();
  const bool renorm = spec_.batch_renorm;
  const ConstMatrixRef input = renorm ? ConstMatrixRef(ws.normalized_input) : x;
  const Eigen::MatrixXf* d = &d_output;
  for (size_t layer = blocks + 1; layer-- > 0;) {
    const ConstMatrixRef layer_input = layer == 0 ? input : ConstMatrixRef(ws.hidden[layer - 1]);
    if (parameter_gradients) linears_[layer].ParameterGradients(layer_input, *d);
    if (layer == 0) break;
    linears_[layer].InputGradient(*d, ws.grad_next);
    std::swap(ws.grad, ws.grad_next);
    // Back through block layer - 1: BatchRenorm, ReLU, LayerNorm, Dropout.
    const size_t b = layer - 1;
    if (renorm) RenormalizeBackward(b + 1, ws, ws.grad, parameter_gradients);
    ReluBackward(renorm ? ws.activated[b] : ws.hidden[b], ws.grad);
    if (spec_.layer_norm)
      norms_[b].Backward(ws.x_hat[b], ws.inv_std[b], ws.grad, ws.grad, parameter_gradients);
    if (dropout_) dropout_->Backward(ws.grad, ws.mask[b]);
    d = &ws.grad;
  }
  if (renorm && (parameter_gradients || input_rows > 0)) {
    // The input's normalisation couples no rows, but in training mode its parameters need every row.
    linears_[0].InputGradient(*d, ws.renorm_input_grad);
    RenormalizeBackward(0, ws, ws.renorm_input_grad, parameter_gradients);
    if (input_rows > 0) ws.input_grad = ws.renorm_input_grad.middleRows(input_first, input_rows);
  } else if (input_rows > 0) {
    linears_[0].InputGradient(*d, ws.input_grad, input_first, input_rows);
  }
}

void Mlp::UpdateStatistics(const MlpWorkspace& ws) {
  if (renorms_.empty()) return;
  if (ws.mode != NormMode::kTraining) throw std::logic_error("Mlp::UpdateStatistics after a kEval pass");
  for (size_t k = 0; k < renorms_.size(); ++k) renorms_[k].UpdateStatistics(ws.renorm[k]);
}

void Mlp::ResetNormalization() {
  for (auto& norm : norms_) {
    norm.scale.value.setOnes();
    norm.bias.value.setZero();
  }
  for (auto& renorm : renorms_) renorm.Reset();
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
