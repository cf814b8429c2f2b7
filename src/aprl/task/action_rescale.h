// Maps a policy action a ∈ [−1,1]¹² to a joint target centred on the nominal standing pose (spec §2.2).
// The map is asymmetric per joint: a = 0 is the nominal pose, a = −1 / +1 the (range-scaled) joint limits.
#pragma once

#include <Eigen/Core>

#include "aprl/robot/go1_constants.h"

namespace aprl {

class ActionRescale {
 public:
  // `action_range` in (0, 1] scales the spans from the nominal pose to the joint limits.
  explicit ActionRescale(double action_range);

  // The joint target q_cmd of `action` (12 values; clipped to [−1, 1] first).
  JointVector ToJointTarget(const Eigen::Ref<const Eigen::VectorXf>& action) const;

  // Bounds that a = −1 and a = +1 reach; the task clips the filtered target to them.
  const JointVector& lower() const { return lower_; }
  const JointVector& upper() const { return upper_; }

 private:
  JointVector center_;
  JointVector lower_;
  JointVector upper_;
};

}  // namespace aprl
