#include "aprl/nn/adam.h"

#include <cmath>

namespace aprl {

Adam::Adam(ParameterList params, const AdamSettings& settings) : params_(std::move(params)), settings_(settings) {
  for (const Parameter* p : params_) {
    m_.push_back(Eigen::MatrixXf::Zero(p->value.rows(), p->value.cols()));
    v_.push_back(Eigen::MatrixXf::Zero(p->value.rows(), p->value.cols()));
  }
}

void Adam::Step() {
  ++steps_;
  const float b1 = settings_.beta1, b2 = settings_.beta2;
  const float c1 = 1.0f / (1.0f - static_cast<float>(std::pow(b1, steps_)));
  const float c2 = 1.0f / (1.0f - static_cast<float>(std::pow(b2, steps_)));
  const float lr = settings_.learning_rate, eps = settings_.epsilon;
  for (size_t i = 0; i < params_.size(); ++i) {
    auto g = params_[i]->grad.array();
    auto m = m_[i].array();
    auto v = v_[i].array();
    m = b1 * m + (1.0f - b1) * g;
    v = b2 * v + (1.0f - b2) * g.square();
    params_[i]->value.array() -= lr * (m * c1) / ((v * c2).sqrt() + eps);
  }
}

void Adam::Reset() {
  for (auto& m : m_) m.setZero();
  for (auto& v : v_) v.setZero();
  steps_ = 0;
}

}  // namespace aprl
