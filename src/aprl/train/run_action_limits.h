// The ActionLimits of a run: its method's limits settings over its task's action rescale (the trainer and
// the evaluation must execute a policy action the same way).
#pragma once

#include "aprl/limits/action_limits.h"
#include "aprl/limits/limits_settings.h"
#include "aprl/task/action_rescale.h"

namespace aprl {

// ActionLimits whose joint spans are the rescale's distances from the nominal pose to its bounds.
ActionLimits RunActionLimits(const LimitsSettings& settings, const ActionRescale& rescale);

}  // namespace aprl
