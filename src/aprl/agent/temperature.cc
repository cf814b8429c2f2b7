#include "aprl/agent/temperature.h"

#include <cmath>

namespace aprl {

Temperature::Temperature(float initial, float target_entropy, float learning_rate, float adam_beta1)
    : initial_(initial),
      target_entropy_(target_entropy),
      log_alpha_("log_alpha", 1, 1),
      adam_({&log_alpha_}, AdamSettings{.learning_rate = learning_rate, .beta1 = adam_beta1}) {
  Reinitialize();
}

void Temperature::Reinitialize() {
  log_alpha_.value(0, 0) = std::log(initial_);
  adam_.Reset();
}

float Temperature::value() const { return std::exp(log_alpha_.value(0, 0)); }

float Temperature::Update(float entropy) {
  const float alpha = value();
  const float loss = alpha * (entropy - target_entropy_);
  log_alpha_.grad(0, 0) = loss;  // d(α (H − H*)) / d log α = α (H − H*)
  adam_.Step();
  return loss;
}

}  // namespace aprl
