// The base of the actor penalties that depend on the soft limit A (hinge, gated L1): an ActionPenalty with
// a weight σ and a limit A that the trainer sets every step before the updates.
#pragma once

#include "aprl/agent/action_penalty.h"

namespace aprl {

class SoftLimitPenalty : public ActionPenalty {
 public:
  SoftLimitPenalty(float weight, float soft_limit) : weight_(weight), soft_limit_(soft_limit) {}

  void set_soft_limit(float soft_limit) { soft_limit_ = soft_limit; }
  float soft_limit() const { return soft_limit_; }
  float weight() const { return weight_; }

 private:
  float weight_;      // σ
  float soft_limit_;  // A
};

}  // namespace aprl
