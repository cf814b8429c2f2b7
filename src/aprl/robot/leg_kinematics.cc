#include "aprl/robot/leg_kinematics.h"

#include <cmath>

namespace aprl {

namespace {

// The two links as one of length l_eff at the angle t_eff halfway between them.
double EffectiveLength(const LegKinematicsSettings& s, double knee) {
  return std::sqrt(s.upper_length * s.upper_length + s.lower_length * s.lower_length +
                   2 * s.upper_length * s.lower_length * std::cos(knee));
}

double SignedHipOffset(int leg, const LegKinematicsSettings& settings) {
  return (leg % 2 == 0 ? -1.0 : 1.0) * settings.hip_offset;
}

}  // namespace

Eigen::Vector3d HipPosition(int leg, const LegKinematicsSettings& settings) {
  return {leg < 2 ? settings.hip_x : -settings.hip_x, leg % 2 == 0 ? -settings.hip_y : settings.hip_y, 0};
}

Eigen::Vector3d FootPosition(int leg, const Eigen::Vector3d& q, const LegKinematicsSettings& settings) {
  const double l_hip = SignedHipOffset(leg, settings), l_eff = EffectiveLength(settings, q[2]);
  const double t_eff = q[1] + q[2] / 2;
  return {-l_eff * std::sin(t_eff), l_hip * std::cos(q[0]) + l_eff * std::sin(q[0]) * std::cos(t_eff),
          l_hip * std::sin(q[0]) - l_eff * std::cos(q[0]) * std::cos(t_eff)};
}

Eigen::Matrix3d FootJacobian(int leg, const Eigen::Vector3d& q, const LegKinematicsSettings& settings) {
  const double l_up = settings.upper_length, l_low = settings.lower_length;
  const double l_hip = SignedHipOffset(leg, settings);
  const double t1 = q[0], t2 = q[1], t3 = q[2];
  const double l_eff = EffectiveLength(settings, t3);
  const double t_eff = t2 + t3 / 2;
  const double s1 = std::sin(t1), c1 = std::cos(t1), s3 = std::sin(t3);
  const double se = std::sin(t_eff), ce = std::cos(t_eff);
  const double knee = l_low * l_up * s3 / l_eff;  // -d(l_eff)/d(t3)
  Eigen::Matrix3d j;
  j << 0, -l_eff * ce, knee * se - l_eff * ce / 2, -l_hip * s1 + l_eff * c1 * ce, -l_eff * s1 * se,
      -knee * s1 * ce - l_eff * s1 * se / 2, l_hip * c1 + l_eff * s1 * ce, l_eff * se * c1,
      knee * c1 * ce + l_eff * se * c1 / 2;
  return j;
}

}  // namespace aprl
