// The Go1 leg's foot velocity from its joint angles and rates, for the velocity estimator: the Jacobian of
// the foot position in the hip frame with respect to (abduction, hip, knee), spec §7.3.
#pragma once

#include <Eigen/Core>

namespace aprl {

// The Go1's dimensions, as in assets/go1/go1.xml; the released estimator used 0.2, 0.2 and 0.08505.
struct LegKinematicsSettings {
  double upper_length = 0.213;  // thigh, m
  double lower_length = 0.213;  // calf, m
  double hip_offset = 0.08;     // lateral hip offset, m; negative on the right legs (FR, RR)
  double hip_x = 0.1881;        // hip joints from the trunk origin: ±x (front legs +)
  double hip_y = 0.04675;       //   and ±y (left legs +), m
};

// Where leg `leg`'s hip joint is in the trunk frame.
Eigen::Vector3d HipPosition(int leg, const LegKinematicsSettings& settings);

// The foot's position relative to its hip joint, trunk-frame axes, at joint angles `q` (hip, thigh, calf).
Eigen::Vector3d FootPosition(int leg, const Eigen::Vector3d& q, const LegKinematicsSettings& settings);
// d(foot position)/d(q) of leg `leg` (0..3: FR, FL, RR, RL) at joint angles `q` (hip, thigh, calf).
Eigen::Matrix3d FootJacobian(int leg, const Eigen::Vector3d& q, const LegKinematicsSettings& settings);

}  // namespace aprl
