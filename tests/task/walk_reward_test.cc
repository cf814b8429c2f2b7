#include "aprl/task/walk_reward.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aprl/core/random.h"
#include "aprl/task/reward_functions.h"

namespace aprl {
namespace {

constexpr double kDt = 0.05;

// The policy action of the step: zero unless a test is about the action cost.
const Eigen::VectorXf kZeroAction = Eigen::VectorXf::Zero(kNumJoints);

// The robot standing level in the nominal pose, at rest.
RobotState Standing() {
  RobotState s;
  s.joint_position = NominalPose();
  return s;
}

Eigen::Vector4d YawQuaternion(double yaw) { return {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)}; }

RewardTerms ComputeOnce(const RobotState& state, const Eigen::Vector3d& velocity,
                        const RobotState& at_reset) {
  WalkReward reward(RewardSettings{}, kDt);
  reward.Reset(at_reset, EulerXYZ(at_reset.orientation));
  return reward.Compute(state, EulerXYZ(state.orientation), velocity, kZeroAction);
}

TEST(RewardFunctionsTest, NearQuadraticBoundShape) {
  EXPECT_DOUBLE_EQ(NearQuadraticBound(1.5, 1.5, 1.5, 1.6), 1.0);
  EXPECT_NEAR(NearQuadraticBound(0.0, 1.5, 1.5, 1.6), 0.0, 1e-15);
  EXPECT_NEAR(NearQuadraticBound(3.0, 1.5, 1.5, 1.6), 0.0, 1e-15);
  EXPECT_NEAR(NearQuadraticBound(-0.3, 1.5, 1.5, 1.6), -0.3 / 1.5, 1e-15);  // linear outside the margin
  EXPECT_NEAR(NearQuadraticBound(3.6, 1.5, 1.5, 1.6), -0.6 / 1.5, 1e-15);
  EXPECT_NEAR(NearQuadraticBound(0.75, 1.5, 1.5, 1.6), 1.0 - std::pow(0.5, 1.6), 1e-15);
}

TEST(RewardFunctionsTest, PoseToleranceIsPointSixOneMarginOut) {
  EXPECT_DOUBLE_EQ(PoseTolerance(0.2, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(PoseTolerance(-0.1, 0.2), 1.0);
  EXPECT_NEAR(PoseTolerance(0.4, 0.2), 0.6, 1e-15);
  EXPECT_NEAR(PoseTolerance(-0.6, 0.2), std::pow(0.6, 4.0), 1e-15);
}

TEST(RewardFunctionsTest, YawChangeScore) {
  const double margin = std::numbers::pi / 4 * kDt;
  EXPECT_DOUBLE_EQ(YawChangeScore(0.0, margin), 1.1);
  EXPECT_NEAR(YawChangeScore(margin, margin), 0.2, 1e-15);
  EXPECT_NEAR(YawChangeScore(0.5 * margin, margin), 1.0 - 0.9 * std::pow(0.5, 1.6) + 0.1, 1e-15);
  EXPECT_NEAR(YawChangeScore(1.5 * margin, margin), 0.1 + 0.1 * std::exp(-1.0), 1e-15);
  EXPECT_NEAR(YawChangeScore(100 * margin, margin), 0.1, 1e-15);
}

TEST(WalkRewardTest, WalkingAtTargetSpeedInNominalPose) {
  const Eigen::Vector3d v(1.5, 0, 0);
  const RewardTerms t = ComputeOnce(Standing(), v, Standing());
  EXPECT_DOUBLE_EQ(t.at("velocity"), 30.0);
  EXPECT_NEAR(t.at("pose"), 0.8, 1e-15);
  EXPECT_DOUBLE_EQ(t.at("smooth_torque"), 0.75);
  EXPECT_DOUBLE_EQ(t.at("roll_rate"), 0.5);
  EXPECT_DOUBLE_EQ(t.at("pitch_rate"), 0.5);
  EXPECT_NEAR(t.at("yaw_change"), 4.0 * (0.1 + 1.5) * 1.1, 1e-12);
  EXPECT_DOUBLE_EQ(t.at("action_cost"), 0.0);  // off by default
  EXPECT_NEAR(t.total(), 30 + 0.8 + 0.75 + 1.0 + 7.04, 1e-12);
}

TEST(WalkRewardTest, ActionCostIsMinusWeightTimesSquaredNormOfClippedAction) {
  RewardSettings settings;
  settings.action_cost_weight = 0.5;
  WalkReward reward(settings, kDt);
  const RobotState s = Standing();
  reward.Reset(s, EulerXYZ(s.orientation));
  Eigen::VectorXf a = Eigen::VectorXf::Zero(kNumJoints);
  a[0] = 0.5f;
  a[3] = -0.25f;
  a[7] = 2.0f;  // executed as 1
  const RewardTerms t = reward.Compute(s, EulerXYZ(s.orientation), Eigen::Vector3d::Zero(), a);
  EXPECT_NEAR(t.at("action_cost"), -0.5 * (0.25 + 0.0625 + 1.0), 1e-7);
  // The total still is the plain sum of the terms.
  double sum = 0;
  for (double v : t.values) sum += v;
  EXPECT_DOUBLE_EQ(t.total(), sum);
  // The default weight leaves the reward unchanged whatever the action.
  WalkReward plain(RewardSettings{}, kDt);
  plain.Reset(s, EulerXYZ(s.orientation));
  EXPECT_DOUBLE_EQ(plain.Compute(s, EulerXYZ(s.orientation), Eigen::Vector3d::Zero(), a).at("action_cost"),
                   0.0);
}

TEST(WalkRewardTest, TermNamesEndWithActionCost) {
  EXPECT_EQ(kNumRewardTerms, 7);
  EXPECT_EQ(kRewardTermNames.back(), "action_cost");
}

TEST(WalkRewardTest, VelocityTermFollowsPitchAndUprightness) {
  RobotState s = Standing();
  const double pitch = 0.3;
  s.orientation = {std::cos(pitch / 2), 0, std::sin(pitch / 2), 0};
  const RewardTerms t = ComputeOnce(s, {1.5, 0, 0}, Standing());
  const double forward = 1.5 * std::cos(pitch);
  const double g = 1.0 - std::pow(std::abs(forward - 1.5) / 1.5, 1.6);
  const double upright = (1 + std::cos(pitch)) / 2;
  EXPECT_NEAR(t.at("velocity"), 30 * g * upright * upright, 1e-12);
  // Upside down pays nothing for speed.
  s.orientation = {0, 1, 0, 0};
  EXPECT_NEAR(ComputeOnce(s, {1.5, 0, 0}, Standing()).at("velocity"), 0.0, 1e-12);
}

TEST(WalkRewardTest, PoseTermDropsOutsideMargins) {
  RobotState s = Standing();
  s.joint_position[0] += 0.2;  // at the hip margin: still 1
  EXPECT_NEAR(ComputeOnce(s, Eigen::Vector3d::Zero(), Standing()).at("pose"), 0.8, 1e-15);
  s.joint_position[1] += 0.8;  // thigh one margin past its 0.4 margin: 0.6
  EXPECT_NEAR(ComputeOnce(s, Eigen::Vector3d::Zero(), Standing()).at("pose"), 2 * 0.6 - 1.2, 1e-12);
}

TEST(WalkRewardTest, SmoothTorqueComparesWithPreviousStep) {
  RobotState at_reset = Standing();
  at_reset.joint_torque.setConstant(2.0);
  RobotState s = Standing();
  s.joint_torque.setConstant(2.0);
  s.joint_torque[4] = 6.0;  // |Δτ| = 4
  WalkReward reward(RewardSettings{}, kDt);
  reward.Reset(at_reset, EulerXYZ(at_reset.orientation));
  EXPECT_NEAR(
      reward.Compute(s, EulerXYZ(s.orientation), Eigen::Vector3d::Zero(), kZeroAction).at("smooth_torque"),
      0.75 - 0.005 * 8.0, 1e-12);
  // Same torque again: no change.
  EXPECT_DOUBLE_EQ(
      reward.Compute(s, EulerXYZ(s.orientation), Eigen::Vector3d::Zero(), kZeroAction).at("smooth_torque"),
      0.75);
}

TEST(WalkRewardTest, AngularRates) {
  RobotState s = Standing();
  s.gyro = {-2.0, 0.5, 3.0};  // the yaw rate is not penalised by these terms
  const RewardTerms t = ComputeOnce(s, Eigen::Vector3d::Zero(), Standing());
  EXPECT_NEAR(t.at("roll_rate"), 0.5 - 0.2 * std::pow(2.0, 1.4), 1e-12);
  EXPECT_NEAR(t.at("pitch_rate"), 0.5 - 0.4 * std::pow(0.5, 1.4), 1e-12);
}

TEST(WalkRewardTest, YawChangeTerm) {
  const double margin = std::numbers::pi / 4 * kDt;
  const Eigen::Vector3d v(0.3, 0.4, 0);  // |v| = 0.5 in any direction counts
  RobotState s = Standing();
  s.orientation = YawQuaternion(0.5 * margin);
  EXPECT_NEAR(ComputeOnce(s, v, Standing()).at("yaw_change"),
              4 * 0.6 * (1.0 - 0.9 * std::pow(0.5, 1.6) + 0.1), 1e-12);
  // Wrapping: from +179° to −179° is a change of 2°, not 358°.
  RobotState before = Standing();
  before.orientation = YawQuaternion(std::numbers::pi - 0.01);
  s.orientation = YawQuaternion(-std::numbers::pi + 0.01);
  const double change = 0.02 / margin;
  EXPECT_NEAR(ComputeOnce(s, v, before).at("yaw_change"), 4 * 0.6 * (1.1 - 0.9 * std::pow(change, 1.6)),
              1e-9);
}

TEST(WalkRewardTest, AHeldHeadingPaysTheSpeedAlongItAndScoresItsError) {
  RewardSettings settings;
  settings.lateral_weight = 0;  // the speed across the heading: the test below
  WalkReward reward(settings, kDt);
  const RobotState s = Standing();
  reward.Reset(s, EulerXYZ(s.orientation));
  const Eigen::Vector3d v(1.2, 0.4, 0);
  const double e = 0.1;  // rad, inside the 10° margin
  const RewardTerms held = reward.Compute(s, EulerXYZ(s.orientation), v, kZeroAction, e);
  // The body velocity turned by the heading error into the start frame: its x part is what pays.
  const double along = 1.2 * std::cos(e) - 0.4 * std::sin(e);
  const RewardTerms straight = ComputeOnce(s, Eigen::Vector3d(along, 0, 0), Standing());
  EXPECT_NEAR(held.at("velocity"), straight.at("velocity"), 1e-12);
  const double margin = 10.0 * std::numbers::pi / 180;
  EXPECT_NEAR(held.at("yaw_change"), 4 * (0.1 + v.norm()) * YawChangeScore(e, margin), 1e-12);
  // A robot that has drifted off its heading pays for it although it turned no further this step.
  const RewardTerms off = reward.Compute(s, EulerXYZ(s.orientation), v, kZeroAction, -margin);
  EXPECT_NEAR(off.at("yaw_change"), 4 * (0.1 + v.norm()) * 0.2, 1e-9);
  // Walking straight ahead at an angle to the start heading pays less than along it.
  const Eigen::Vector3d ahead(1.2, 0, 0);
  EXPECT_LT(reward.Compute(s, EulerXYZ(s.orientation), ahead, kZeroAction, margin).at("velocity"),
            reward.Compute(s, EulerXYZ(s.orientation), ahead, kZeroAction, 0.0).at("velocity"));
}

TEST(WalkRewardTest, TheLateralWeightTakesTheSpeedAcrossTheHeadingOffTheForwardSpeed) {
  RewardSettings settings;
  settings.lateral_weight = 0.5;
  WalkReward reward(settings, kDt);
  const RobotState s = Standing();
  reward.Reset(s, EulerXYZ(s.orientation));
  const double e = 0.1;
  const Eigen::Vector3d v(0.8, -0.3, 0);
  const double along = 0.8 * std::cos(e) + 0.3 * std::sin(e);
  const double across = 0.8 * std::sin(e) - 0.3 * std::cos(e);
  const RewardTerms crab = reward.Compute(s, EulerXYZ(s.orientation), v, kZeroAction, e);
  const RewardTerms slower =
      ComputeOnce(s, Eigen::Vector3d(along - 0.5 * std::abs(across), 0, 0), Standing());
  EXPECT_NEAR(crab.at("velocity"), slower.at("velocity"), 1e-12);
  // Straight along the heading costs nothing.
  const RewardTerms straight =
      reward.Compute(s, EulerXYZ(s.orientation), Eigen::Vector3d(0.8, 0, 0), kZeroAction, std::nullopt);
  EXPECT_NEAR(straight.at("velocity"), ComputeOnce(s, Eigen::Vector3d(0.8, 0, 0), Standing()).at("velocity"),
              1e-12);
}

TEST(WalkRewardTest, YawChangeWindowAverages) {
  RewardSettings settings;
  settings.yaw_change_window = 2;
  const double margin = std::numbers::pi / 4 * kDt;
  WalkReward reward(settings, kDt);
  RobotState s = Standing();
  reward.Reset(s, EulerXYZ(s.orientation));
  s.orientation = YawQuaternion(margin);
  reward.Compute(s, EulerXYZ(s.orientation), Eigen::Vector3d::Zero(), kZeroAction);  // changes: [margin]
  const double second =
      reward.Compute(s, EulerXYZ(s.orientation), Eigen::Vector3d::Zero(), kZeroAction).at("yaw_change");
  // Changes [margin, 0]: mean margin / 2; the window's √N scales the weight.
  EXPECT_NEAR(second, 4 * std::sqrt(2.0) * 0.1 * (1.0 - 0.9 * std::pow(0.5, 1.6) + 0.1), 1e-12);
}

// Mean reward per step of a robot standing still, its observed velocity noise of 0.05 m/s per axis.
double StandingStillReward(const RewardSettings& settings) {
  WalkReward reward(settings, kDt);
  const RobotState s = Standing();
  reward.Reset(s, EulerXYZ(s.orientation));
  Rng rng(3, "test");
  double sum = 0;
  constexpr int kSteps = 4000;
  for (int i = 0; i < kSteps; ++i) {
    const Eigen::Vector3d noise(0.05 * rng.Normal(), 0.05 * rng.Normal(), 0.05 * rng.Normal());
    sum += reward.Compute(s, EulerXYZ(s.orientation), noise, kZeroAction).total();
  }
  return sum / kSteps;
}

TEST(WalkRewardTest, StandingStillWithVelocityNoiseGivesAboutThreePointThree) {
  RewardSettings released;
  released.lateral_weight = 0;
  // 0.8 + 0.75 + 1.0 + 4·(0.1 + E|v| ≈ 0.08)·1.1 ≈ 3.34, plus ≈ 0.24 from the velocity term, whose bound is
  // steeper for positive than for negative noise.
  const double standing = StandingStillReward(released);
  EXPECT_NEAR(standing, 3.3 + 0.24, 0.1);
  // The lateral term takes E|noise_y| = 0.05·√(2/π) ≈ 0.04 m/s off the paid speed, where the bound is steep.
  EXPECT_LT(StandingStillReward(RewardSettings{}), standing - 0.5);
}

TEST(WalkRewardTest, UnknownTermNameThrows) { EXPECT_THROW(RewardTerms{}.at("energy"), std::out_of_range); }

}  // namespace
}  // namespace aprl
