#include "aprl/task/orientation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace aprl {
namespace {

Eigen::Vector4d Wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

Eigen::Quaterniond FromXYZ(double roll, double pitch, double yaw) {
  return Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
}

TEST(OrientationTest, RecoversXYZAngles) {
  for (const auto& [roll, pitch, yaw] :
       {std::array{0.3, -0.2, 1.0}, std::array{-1.0, 0.7, -2.5}, std::array{0.0, 0.0, 3.0}}) {
    const EulerAngles e = EulerXYZ(Wxyz(FromXYZ(roll, pitch, yaw)));
    EXPECT_NEAR(e.roll, roll, 1e-12);
    EXPECT_NEAR(e.pitch, pitch, 1e-12);
    EXPECT_NEAR(e.yaw, yaw, 1e-12);
  }
}

TEST(OrientationTest, UnnormalisedQuaternion) {
  const EulerAngles e = EulerXYZ(3.0 * Wxyz(FromXYZ(0.2, 0.1, -0.4)));
  EXPECT_NEAR(e.roll, 0.2, 1e-12);
  EXPECT_NEAR(UprightCosine(3.0 * Wxyz(FromXYZ(0.2, 0.1, -0.4))), std::cos(0.2) * std::cos(0.1), 1e-12);
}

TEST(OrientationTest, GimbalLockPutsTurnIntoYaw) {
  const EulerAngles e = EulerXYZ(Wxyz(FromXYZ(0.0, std::numbers::pi / 2, 0.0)));
  EXPECT_DOUBLE_EQ(e.roll, 0.0);
  EXPECT_DOUBLE_EQ(e.pitch, std::numbers::pi / 2);
}

TEST(OrientationTest, UprightCosine) {
  EXPECT_DOUBLE_EQ(UprightCosine({1, 0, 0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(UprightCosine({0, 1, 0, 0}), -1.0);
  EXPECT_NEAR(UprightCosine(Wxyz(FromXYZ(0, 0, 2.0))), 1.0, 1e-15);  // yaw does not tilt
}

}  // namespace
}  // namespace aprl
