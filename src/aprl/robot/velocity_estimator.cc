#include "aprl/robot/velocity_estimator.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace aprl {

VelocityEstimator::VelocityEstimator(const VelocityEstimatorSettings& settings)
    : settings_(settings),
      p_(settings.initial_covariance * Eigen::Matrix3d::Identity()),
      support_(settings.robot_weight) {}

void VelocityEstimator::Reset() {
  x_.setZero();
  z_.setZero();
  support_ = settings_.robot_weight;
}

bool VelocityEstimator::KinematicVelocity(const RobotState& reading, Eigen::Vector3d* velocity) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int touching = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (reading.foot_force[leg] < settings_.contact_threshold[leg]) continue;
    const Eigen::Vector3d q = reading.joint_position.segment<3>(3 * leg);
    const Eigen::Vector3d dq = reading.joint_velocity.segment<3>(3 * leg);
    sum += FootJacobian(leg, q, settings_.legs) * dq;
    if (settings_.include_rotation) {
      const Eigen::Vector3d foot = HipPosition(leg, settings_.legs) + FootPosition(leg, q, settings_.legs);
      sum += reading.gyro.cross(foot);
    }
    ++touching;
  }
  if (touching == 0) return false;
  *velocity = -sum / touching;  // a foot that stands still moves backwards relative to the body
  return true;
}

const Eigen::Vector3d& VelocityEstimator::Step(const RobotState& reading, double dt) {
  const Eigen::Vector4d& o = reading.orientation;
  const Eigen::Quaterniond body_to_world(o[0], o[1], o[2], o[3]);
  const Eigen::Vector3d gravity_in_body =
      body_to_world.normalized().conjugate() * Eigen::Vector3d(0, 0, settings_.gravity);
  x_ += (reading.accelerometer - gravity_in_body) * dt;
  const double share = settings_.noise_period > 0 ? dt / settings_.noise_period : 1.0;
  p_ += settings_.process_noise * share * Eigen::Matrix3d::Identity();

  support_ += std::min(1.0, dt / settings_.support_window) * (reading.foot_force.sum() - support_);
  const bool feels_gravity = reading.accelerometer.norm() > 0.8 * settings_.gravity;  // not in flight
  if (feels_gravity && support_ < settings_.support_fraction * settings_.robot_weight) {
    z_.setZero();  // the trunk rests on the ground
  } else {
    KinematicVelocity(reading, &z_);  // keeps the previous measurement when no foot touches
  }
  const Eigen::Matrix3d r = settings_.measurement_noise * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d k = p_ * (p_ + r).inverse();
  x_ += k * (z_ - x_);
  const Eigen::Matrix3d i_k = Eigen::Matrix3d::Identity() - k;
  p_ = i_k * p_ * i_k.transpose() + k * r * k.transpose();  // Joseph form
  return x_;
}

}  // namespace aprl
