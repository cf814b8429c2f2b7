#include "aprl/task/action_pipeline.h"

namespace aprl {

ActionPipeline::ActionPipeline(double action_range, double filter_cutoff_hz, double control_dt)
    : rescale_(action_range), filter_(filter_cutoff_hz, 1.0 / control_dt) {}

void ActionPipeline::Reset() { filter_.Reset(NominalPose()); }

JointCommand ActionPipeline::Apply(const Eigen::Ref<const Eigen::VectorXf>& action) {
  JointCommand command;
  command.commanded = rescale_.ToJointTarget(action);
  // The filter's step response overshoots (complex poles), so its output can leave the range it was fed.
  command.target = filter_.Filter(command.commanded).cwiseMax(rescale_.lower()).cwiseMin(rescale_.upper());
  return command;
}

}  // namespace aprl
