// The fall condition that ends an episode (spec §5): the trunk rolled or pitched past the task's limits.
// Checked on the current orientation after every control step.
#pragma once

#include "aprl/task/orientation.h"
#include "aprl/task/task_settings.h"

namespace aprl {

// True when |roll| > max_abs_roll_deg, pitch < min_pitch_deg or pitch > max_pitch_deg.
bool IsFall(const EulerAngles& angles, const TaskSettings& settings);

}  // namespace aprl
