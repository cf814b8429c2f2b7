// The task's action pipeline (spec §2.2-§2.5): rescale around the nominal pose, low-pass filter, clip.
// Its output is the joint set-point sent to the robot, which interpolates it and runs the PD law itself.
#pragma once

#include <Eigen/Core>

#include "aprl/robot/go1_constants.h"
#include "aprl/task/action_filter.h"
#include "aprl/task/action_rescale.h"

namespace aprl {

// Both ends of one pass: the commanded target before the filter and the set-point after filter and clip.
struct JointCommand {
  JointVector commanded;  // q_cmd, the rescaled action (the observation's "previous joint target")
  JointVector target;     // filtered and clipped set-point sent to the robot
};

class ActionPipeline {
 public:
  // `action_range` as in ActionRescale; the filter runs at the control rate 1 / control_dt.
  ActionPipeline(double action_range, double filter_cutoff_hz, double control_dt);

  // Starts an episode: the filter's histories hold the nominal pose, where the robot is put at reset.
  void Reset();
  // One control step's action (12 values in [−1, 1], clipped otherwise) to its joint command.
  JointCommand Apply(const Eigen::Ref<const Eigen::VectorXf>& action);

  const ActionRescale& rescale() const { return rescale_; }
  ActionFilter& filter() { return filter_; }
  const ActionFilter& filter() const { return filter_; }

 private:
  ActionRescale rescale_;
  ActionFilter filter_;
};

}  // namespace aprl
