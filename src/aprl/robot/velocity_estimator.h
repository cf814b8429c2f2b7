// The body velocity without a camera (spec §7.3): a Kalman filter that predicts with the accelerometer
// (gravity removed) and corrects with the leg-kinematics velocity of the feet in contact.
#pragma once

#include <Eigen/Core>

#include "aprl/robot/leg_kinematics.h"
#include "aprl/robot/robot.h"

namespace aprl {

struct VelocityEstimatorSettings {
  double process_noise = 0.0306;  // Q = q·I per step (the released code's, not scaled by dt)
  // > 0: q is per this many seconds and a step of dt adds q·dt/noise_period, so the filter run on every
  // 1 kHz state has the released code's noise per 50 ms policy step; 0: per step, as released
  double noise_period = 0;
  double measurement_noise = 0.00621;  // R = r·I
  double initial_covariance = 0.1;     // P0 = p·I
  double gravity = 9.81;               // m/s²
  // a foot touches when its force reaches this, per leg FR, FL, RR, RL: 0.2 of the observation's 50 N
  // scale, which on the calibrated real Go1 (go1/foot_force.h) is the released code's 0.8·n + 0.2·h
  Eigen::Vector4d contact_threshold{10, 10, 10, 10};
  LegKinematicsSettings legs;
  // When the feet together carry less than this share of the robot's weight (averaged over
  // support_window) while the IMU feels gravity, the trunk rests on the ground (fallen, or kneeling on its
  // thighs): paddling feet then slide and say nothing of the body, which rests, so the measurement is zero
  // velocity. Without it a policy learns to paddle lying down for a velocity reward. 0 (the released
  // estimator) turns it off; `aprl robot` uses real.estimator_support_fraction.
  double support_fraction = 0;
  double support_window = 0.1;  // s
  double robot_weight = 117.6;  // N: the Go1's mass (12.0 kg) × g
  // add the trunk's rotation (gyro × foot position) to each foot's motion; the released code leaves it out
  bool include_rotation = true;
};

class VelocityEstimator {
 public:
  explicit VelocityEstimator(const VelocityEstimatorSettings& settings);

  // New episode: the estimate and the kinematic measurement back to zero (the covariance is kept).
  void Reset();
  // One step of `dt` seconds since the previous reading: predict, then update if a foot touches.
  // Returns the body-frame velocity estimate, m/s.
  const Eigen::Vector3d& Step(const RobotState& reading, double dt);

  const Eigen::Vector3d& velocity() const { return x_; }
  // The legs' measurement of the last step (the previous one when no foot touched).
  const Eigen::Vector3d& kinematic_velocity() const { return z_; }
  // Body velocity from the feet in contact of `reading`, or false when no foot touches.
  bool KinematicVelocity(const RobotState& reading, Eigen::Vector3d* velocity) const;

 private:
  VelocityEstimatorSettings settings_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d p_;
  Eigen::Vector3d z_ = Eigen::Vector3d::Zero();
  double support_ = 0;  // Σ foot force averaged over support_window, N
};

}  // namespace aprl
