#include "aprl/task/observation.h"

namespace aprl {

Eigen::VectorXf BuildObservation(const RobotState& state, const EulerAngles& angles,
                                 const Eigen::Vector3d& observed_velocity, const JointVector& previous_target,
                                 std::optional<double> heading_error) {
  Eigen::VectorXf obs(ObservationDim(heading_error.has_value()));
  obs.segment<4>(kObsFootForce) = (state.foot_force / kFootForceScale).cast<float>();
  obs[kObsImu + 0] = static_cast<float>(angles.roll);
  obs[kObsImu + 1] = static_cast<float>(angles.pitch);
  obs[kObsImu + 2] = static_cast<float>(state.gyro.x());
  obs[kObsImu + 3] = static_cast<float>(state.gyro.y());
  obs.segment<kNumJoints>(kObsJointPosition) = state.joint_position.cast<float>();
  obs.segment<kNumJoints>(kObsJointVelocity) = state.joint_velocity.cast<float>();
  obs.segment<3>(kObsBodyVelocity) = observed_velocity.cast<float>();
  obs.segment<kNumJoints>(kObsJointTorque) = state.joint_torque.cast<float>();
  obs.segment<kNumJoints>(kObsPreviousTarget) = previous_target.cast<float>();
  if (heading_error) {
    obs[kObsHeading + 0] = static_cast<float>(*heading_error);
    obs[kObsHeading + 1] = static_cast<float>(state.gyro.z());
  }
  return obs;
}

}  // namespace aprl
