#include "aprl/task/orientation.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace aprl {

EulerAngles EulerXYZ(const Eigen::Vector4d& quaternion) {
  const Eigen::Matrix3d r = Eigen::Quaterniond(quaternion[0], quaternion[1], quaternion[2], quaternion[3])
                                .normalized()
                                .toRotationMatrix();
  // Near pitch ±90° roll and yaw are not separable; the convention then puts the whole turn into yaw.
  constexpr double kGimbalLock = 1.0 - 1e-6;
  if (r(0, 2) > kGimbalLock) return {0.0, std::numbers::pi / 2, std::atan2(r(1, 0), r(1, 1))};
  if (r(0, 2) < -kGimbalLock) return {0.0, -std::numbers::pi / 2, std::atan2(r(1, 0), r(1, 1))};
  return {-std::atan2(r(1, 2), r(2, 2)), std::asin(r(0, 2)), -std::atan2(r(0, 1), r(0, 0))};
}

double WrapAngle(double x) {
  const double two_pi = 2.0 * std::numbers::pi;
  const double shifted = std::fmod(x + std::numbers::pi, two_pi);
  return (shifted < 0.0 ? shifted + two_pi : shifted) - std::numbers::pi;
}

double UprightCosine(const Eigen::Vector4d& quaternion) {
  const double x = quaternion[1];
  const double y = quaternion[2];
  return 1.0 - 2.0 * (x * x + y * y) / quaternion.squaredNorm();
}

}  // namespace aprl
