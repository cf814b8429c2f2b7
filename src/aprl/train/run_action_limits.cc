#include "aprl/train/run_action_limits.h"

#include "aprl/robot/go1_constants.h"

namespace aprl {
namespace {

// Joint-space distance from the nominal pose to a bound of the rescale, per joint.
Eigen::VectorXf Span(const JointVector& bound) { return (bound - NominalPose()).cwiseAbs().cast<float>(); }

}  // namespace

ActionLimits RunActionLimits(const LimitsSettings& settings, const ActionRescale& rescale) {
  return ActionLimits(settings, Span(rescale.lower()), Span(rescale.upper()));
}

}  // namespace aprl
