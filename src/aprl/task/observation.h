// The policy's observation of the Go1 walking task: 59 floats in the order of spec §3.
// Everything is raw SI units except the foot forces, which are scaled to about 1 per foot when standing.
#pragma once

#include <Eigen/Core>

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
inline constexpr int kActionDim = kNumJoints;

inline constexpr double kFootForceScale = 50.0;  // N

// The observation of `state`, with the noisy velocity the agent sees and the previous joint target.
Eigen::VectorXf BuildObservation(const RobotState& state, const EulerAngles& angles,
                                 const Eigen::Vector3d& observed_velocity,
                                 const JointVector& previous_target);

}  // namespace aprl
