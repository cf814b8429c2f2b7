// Roll, pitch and yaw of the trunk from its quaternion, in the XYZ convention the task uses everywhere
// (spec §3: R = Rx(roll)·Ry(pitch)·Rz(yaw), body to world), and the upright cosine of the reward.
#pragma once

#include <Eigen/Core>

namespace aprl {

struct EulerAngles {
  double roll = 0;   // rad
  double pitch = 0;  // rad
  double yaw = 0;    // rad
};

// `quaternion` is w, x, y, z (body to world); it need not be normalised.
EulerAngles EulerXYZ(const Eigen::Vector4d& quaternion);

// `x` wrapped into [−π, π) the way the reward's yaw terms do (spec §4).
double WrapAngle(double x);

// The z-z element of the rotation matrix: 1 when the trunk is level, −1 upside down.
double UprightCosine(const Eigen::Vector4d& quaternion);

}  // namespace aprl
