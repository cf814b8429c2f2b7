// The interface of the actor penalties that depend on the soft limit A (hinge, gated L1): an ActionPenalty
// whose limit the trainer sets every step before the updates.
#pragma once

#include "aprl/agent/action_penalty.h"

namespace aprl {

// A penalty whose soft limit the trainer updates every step.
class SoftLimitPenalty : public ActionPenalty {
 public:
  virtual void set_soft_limit(float soft_limit) = 0;
};

}  // namespace aprl
