#include "aprl/task/action_rescale.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace aprl {

ActionRescale::ActionRescale(double action_range)
    : center_(NominalPose()),
      lower_(center_ + (JointLowerLimits() - center_) * action_range),
      upper_(center_ + (JointUpperLimits() - center_) * action_range) {
  if (!(action_range > 0.0 && action_range <= 1.0)) {
    throw std::invalid_argument("action_range must be in (0, 1], got " + std::to_string(action_range));
  }
}

JointVector ActionRescale::ToJointTarget(const Eigen::Ref<const Eigen::VectorXf>& action) const {
  if (action.size() != kNumJoints) {
    throw std::invalid_argument("an action has " + std::to_string(kNumJoints) + " values, got " +
                                std::to_string(action.size()));
  }
  JointVector target;
  for (int j = 0; j < kNumJoints; ++j) {
    const double a = std::clamp(static_cast<double>(action[j]), -1.0, 1.0);
    // Each side has its own span so that a = 0 stays the nominal pose although it is off-centre in the range.
    target[j] =
        a < 0.0 ? center_[j] + a * (center_[j] - lower_[j]) : center_[j] + a * (upper_[j] - center_[j]);
  }
  return target;
}

}  // namespace aprl
