// The Robot interface: what the walking task needs from a Go1, simulated (MujocoGo1) or real (go1/).
// The robot runs the joint PD controller itself and interpolates the set-point over each control period.
#pragma once

#include <array>
#include <limits>
#include <optional>

#include <Eigen/Core>

#include "aprl/robot/go1_constants.h"

namespace aprl {

// One reading of the robot's sensors (delayed by the configured latency where the robot has one).
struct RobotState {
  JointVector joint_position = JointVector::Zero();  // rad, joint order of go1_constants.h
  JointVector joint_velocity = JointVector::Zero();  // rad/s
  JointVector joint_torque = JointVector::Zero();    // N·m applied by the PD controller (after limits)
  Eigen::Vector4d orientation{1, 0, 0, 0};           // quaternion w, x, y, z (body to world)
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();           // rad/s, body frame
  Eigen::Vector3d accelerometer = Eigen::Vector3d::Zero();  // m/s², body frame (includes gravity reaction)
  Eigen::Vector3d body_velocity = Eigen::Vector3d::Zero();  // m/s, body frame, noiseless
  // m/s, body frame: an outside measurement (the odometry stream) where body_velocity is the robot's own
  // estimate; NaN where body_velocity is the truth already (the simulator) or nothing outside measures it
  Eigen::Vector3d reference_velocity = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector4d foot_force = Eigen::Vector4d::Zero();     // N, normal contact force FR, FL, RR, RL
  double time = 0;                                          // s since the last reset
};

// Joint-level control settings shared by the simulated and the real robot.
struct RobotSettings {
  double kp = 20.0;                   // PD position gain, N·m/rad
  double kd = 1.0;                    // PD velocity gain, N·m·s/rad
  double power_protect_factor = 0.6;  // torque limit = actuator limit × this factor
  std::array<double, 3> actuator_torque_limit = kActuatorTorqueLimit;  // hip, thigh, calf, N·m
  double control_dt = 0.05;           // control period, s (20 Hz)
  // Fraction of the way from the previous to the new set-point covered at the end of a control period:
  // 1 = a full linear blend over the period (the real Go1), 0.4 = the released code's quirk; the
  // set-point never passes the new target, so values above 1 reach it before the period ends.
  double interpolation_fraction = 1.0;
};

class Robot {
 public:
  virtual ~Robot() = default;
  // Places the robot at rest in `pose`, makes `pose` the PD set-point and returns the first reading.
  virtual RobotState Reset(const JointVector& pose) = 0;
  // Commands a new set-point (inside the joint limits) and returns the reading one control period later.
  virtual RobotState Act(const JointVector& target) = 0;
  // The control period in seconds.
  virtual double control_dt() const = 0;
  // The trunk's position on the ground (world x, y), m, where something measures it; none by default.
  virtual std::optional<Eigen::Vector2d> ground_position() const { return std::nullopt; }
};

}  // namespace aprl
