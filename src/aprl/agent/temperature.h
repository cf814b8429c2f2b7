// The SAC temperature α = exp(log α), trained so the policy entropy approaches a target.
// Loss α·(H − H_target) with the gradient taken with respect to log α, one Adam step per call.
#pragma once

#include "aprl/nn/adam.h"
#include "aprl/nn/parameter.h"

namespace aprl {

class Temperature {
 public:
  Temperature(float initial, float target_entropy, float learning_rate, float adam_beta1 = 0.9f);

  // log α ← log(initial); optimizer reset.
  void Reinitialize();
  // One step on α·(entropy − target); returns the loss.
  float Update(float entropy);

  float value() const;
  float target_entropy() const { return target_entropy_; }
  Parameter& log_alpha() { return log_alpha_; }
  Adam& optimizer() { return adam_; }

 private:
  float initial_, target_entropy_;
  Parameter log_alpha_;
  Adam adam_;
};

}  // namespace aprl
