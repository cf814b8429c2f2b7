// The policy's observation of the Go1 walking task: 59 floats in the order of spec §3, and 2 more when the
// task holds its start heading. Everything is raw SI units except the foot forces, which are scaled to about
// 1 per foot when standing.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "aprl/robot/go1_constants.h"
#include "aprl/robot/robot.h"
#include "aprl/task/orientation.h"

namespace aprl {

// Where each part of the observation starts.
inline constexpr int kObsFootForce = 0;        // 4: normal contact force / kFootForceScale, FR, FL, RR, RL
inline constexpr int kObsImu = 4;              // 4: roll, pitch (rad), ω_x, ω_y (rad/s, body frame)
inline constexpr int kObsJointPosition = 8;    // 12: rad
inline constexpr int kObsJointVelocity = 20;   // 12: rad/s
inline constexpr int kObsBodyVelocity = 32;    // 3: body-frame velocity with noise, m/s
inline constexpr int kObsJointTorque = 35;     // 12: applied torques, N·m
inline constexpr int kObsPreviousTarget = 47;  // 12: q_cmd of the action just executed, rad
inline constexpr int kObservationDim = 59;
// With task.hold_heading: wrap(yaw − start yaw) in rad, then ω_z in rad/s (body frame).
inline constexpr int kObsHeading = 59;
inline constexpr int kHeadingObservationDim = 2;
inline constexpr int kActionDim = kNumJoints;

inline constexpr double kFootForceScale = 50.0;  // N

// The observation's length for a task that holds its start heading or not.
constexpr int ObservationDim(bool hold_heading) {
  return kObservationDim + (hold_heading ? kHeadingObservationDim : 0);
}

// The observation of `state`, with the noisy velocity the agent sees and the previous joint target; with a
// `heading_error` (rad), the heading part is appended.
Eigen::VectorXf BuildObservation(const RobotState& state, const EulerAngles& angles,
                                 const Eigen::Vector3d& observed_velocity, const JointVector& previous_target,
                                 std::optional<double> heading_error = std::nullopt);

}  // namespace aprl
