#include "aprl/task/observation.h"

#include <gtest/gtest.h>

namespace aprl {
namespace {

TEST(ObservationTest, SizeAndOrder) {
  RobotState s;
  s.foot_force = {50, 100, 25, 0};
  s.gyro = {0.1, -0.2, 0.3};
  for (int j = 0; j < kNumJoints; ++j) {
    s.joint_position[j] = 1 + j;
    s.joint_velocity[j] = 100 + j;
    s.joint_torque[j] = 200 + j;
  }
  const EulerAngles angles{0.05, -0.07, 1.2};
  const Eigen::Vector3d velocity(0.4, -0.5, 0.6);
  JointVector previous;
  for (int j = 0; j < kNumJoints; ++j) previous[j] = 300 + j;

  const Eigen::VectorXf obs = BuildObservation(s, angles, velocity, previous);
  ASSERT_EQ(obs.size(), 59);
  EXPECT_EQ(kObservationDim, 59);
  EXPECT_EQ(kActionDim, 12);
  const float expected_head[] = {1.0f, 2.0f, 0.5f, 0.0f, 0.05f, -0.07f, 0.1f, -0.2f};
  for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(obs[i], expected_head[i]) << i;
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_FLOAT_EQ(obs[8 + j], 1 + j);
    EXPECT_FLOAT_EQ(obs[20 + j], 100 + j);
    EXPECT_FLOAT_EQ(obs[35 + j], 200 + j);
    EXPECT_FLOAT_EQ(obs[47 + j], 300 + j);
  }
  EXPECT_FLOAT_EQ(obs[32], 0.4f);
  EXPECT_FLOAT_EQ(obs[33], -0.5f);
  EXPECT_FLOAT_EQ(obs[34], 0.6f);
}

TEST(ObservationTest, AHeldHeadingAppendsItsErrorAndTheYawRate) {
  RobotState s;
  s.gyro = {0.1, -0.2, 0.3};
  const EulerAngles angles{0.05, -0.07, 1.2};
  const Eigen::Vector3d velocity(0.4, -0.5, 0.6);
  const JointVector previous = NominalPose();
  const Eigen::VectorXf plain = BuildObservation(s, angles, velocity, previous);
  const Eigen::VectorXf held = BuildObservation(s, angles, velocity, previous, -0.25);
  ASSERT_EQ(held.size(), ObservationDim(true));
  EXPECT_EQ(ObservationDim(true), 61);
  EXPECT_EQ(ObservationDim(false), kObservationDim);
  EXPECT_EQ(held.head(kObservationDim), plain);
  EXPECT_FLOAT_EQ(held[kObsHeading], -0.25f);
  EXPECT_FLOAT_EQ(held[kObsHeading + 1], 0.3f);
}

}  // namespace
}  // namespace aprl
