#include "aprl/robot/velocity_estimator.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "aprl/robot/mujoco_go1.h"
#include "mujoco_test_util.h"

namespace aprl {
namespace {

// The foot's centre in the trunk frame, for joint angles `q` of every leg.
Eigen::Vector3d FootInTrunk(MujocoGo1& robot, const JointVector& q, int leg) {
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  for (int j = 0; j < kNumJoints; ++j) d->qpos[7 + j] = q[j];
  mj_kinematics(m, d);
  const int trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
  const std::string site_name = std::string(kLegNames[leg]) + "_foot";
  const int site = mj_name2id(m, mjOBJ_SITE, site_name.c_str());
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(d->xmat + 9 * trunk);
  const Eigen::Vector3d offset = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site) -
                                 Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * trunk);
  return rotation.transpose() * offset;
}

TEST(FootJacobianTest, MatchesTheModelsFootMotion) {
  MujocoGo1 robot(FlatSim(), RobotSettings{}, 1);
  robot.Reset(NominalPose());
  const double h = 1e-6;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (const Eigen::Vector3d& angles : {Eigen::Vector3d(0.0, 0.8, -1.6), Eigen::Vector3d(0.3, 0.2, -2.0),
                                          Eigen::Vector3d(-0.4, 1.2, -1.0)}) {
      JointVector q = NominalPose();
      q.segment<3>(3 * leg) = angles;
      const Eigen::Matrix3d jacobian = FootJacobian(leg, angles, LegKinematicsSettings{});
      const Eigen::Vector3d foot =
          HipPosition(leg, LegKinematicsSettings{}) + FootPosition(leg, angles, LegKinematicsSettings{});
      EXPECT_LT((foot - FootInTrunk(robot, q, leg)).norm(), 1e-9) << kLegNames[leg];
      for (int k = 0; k < 3; ++k) {
        JointVector plus = q, minus = q;
        plus[3 * leg + k] += h;
        minus[3 * leg + k] -= h;
        const Eigen::Vector3d numeric =
            (FootInTrunk(robot, plus, leg) - FootInTrunk(robot, minus, leg)) / (2 * h);
        EXPECT_LT((jacobian.col(k) - numeric).norm(), 1e-6)
            << kLegNames[leg] << " joint " << k << ": formula " << jacobian.col(k).transpose() << ", model "
            << numeric.transpose();
      }
    }
  }
}

struct TrotResult {
  double truth_rms = 0;       // of the true horizontal body velocity, m/s
  double estimate_rmse = 0;   // of the filter's estimate
  double kinematic_rmse = 0;  // of the legs' measurement alone
};

// A trot in place (diagonal legs step together at 2 Hz) while the simulator's random pushes move the trunk
// around for 20 s; the estimates are compared with the simulator's true body velocity, horizontally.
TrotResult Trot(const VelocityEstimatorSettings& settings, double push_fraction) {
  SimSettings sim = FlatSim();
  sim.push_force_fraction = push_fraction;
  MujocoGo1 robot(sim, RobotSettings{}, 7);
  robot.Reset(NominalPose());
  VelocityEstimator estimator(settings);
  double error = 0, truth = 0, kinematic = 0;
  int n = 0;
  const double dt = robot.control_dt();
  for (int step = 0; step < 400; ++step) {
    JointVector target = NominalPose();
    const double phase = 2 * M_PI * 2.0 * step * dt;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double lift = std::max(0.0, std::sin(phase + ((leg == 0 || leg == 3) ? 0 : M_PI)));
      target[3 * leg + 1] += 0.15 * lift;
      target[3 * leg + 2] -= 0.3 * lift;
    }
    const RobotState reading = robot.Act(target);
    estimator.Step(reading, dt);
    EXPECT_GT(robot.trunk_position().z(), 0.2) << "the trot fell over at step " << step;
    if (step < 20) continue;  // the filter settles from zero
    error += (estimator.velocity() - reading.body_velocity).head<2>().squaredNorm();
    kinematic += (estimator.kinematic_velocity() - reading.body_velocity).head<2>().squaredNorm();
    truth += reading.body_velocity.head<2>().squaredNorm();
    ++n;
  }
  return {std::sqrt(truth / n), std::sqrt(error / n), std::sqrt(kinematic / n)};
}

TEST(VelocityEstimatorTest, TracksTheTrueVelocityOfATrottingRobot) {
  const TrotResult with = Trot(VelocityEstimatorSettings{}, 0.18);
  VelocityEstimatorSettings released;  // the released estimator: no rotation term
  released.include_rotation = false;
  const TrotResult without = Trot(released, 0.18);
  std::printf(
      "true horizontal velocity RMS %.3f m/s; estimate RMSE %.3f m/s (legs alone %.3f), without the "
      "rotation term %.3f m/s (legs alone %.3f)\n",
      with.truth_rms, with.estimate_rmse, with.kinematic_rmse, without.estimate_rmse, without.kinematic_rmse);
  EXPECT_GT(with.truth_rms, 0.05);  // the pushes do move the robot
  EXPECT_LT(with.estimate_rmse, 0.3 * with.truth_rms);
  EXPECT_LT(with.estimate_rmse, without.estimate_rmse);  // the trunk's rotation matters
}

TEST(VelocityEstimatorTest, AccelerometerAloneIntegratesBetweenContacts) {
  VelocityEstimatorSettings settings;
  VelocityEstimator estimator(settings);
  RobotState airborne;  // no foot touches; level; 1 m/s² forward on top of gravity's reaction
  airborne.accelerometer = Eigen::Vector3d(1.0, 0, settings.gravity);
  for (int i = 0; i < 10; ++i) estimator.Step(airborne, 0.05);
  // with the kinematic measurement stuck at zero the update pulls back, but the estimate grows forward
  EXPECT_GT(estimator.velocity().x(), 0.0);
  EXPECT_NEAR(estimator.velocity().z(), 0.0, 1e-9);
  estimator.Reset();
  EXPECT_EQ(estimator.velocity(), Eigen::Vector3d::Zero());
}

// A robot kneeling on its trunk (40% of its weight on the feet, gravity felt) paddles its legs: the legs
// would report motion, the support check reports rest.
TEST(VelocityEstimatorTest, ATrunkRestingOnTheGroundIsAtRest) {
  RobotState kneeling;
  kneeling.joint_position = NominalPose();
  kneeling.joint_velocity.setConstant(3.0);
  kneeling.foot_force.setConstant(0.4 * 117.6 / 4);  // each foot above the 10 N contact threshold
  kneeling.accelerometer = Eigen::Vector3d(0, 0, 9.81);
  VelocityEstimatorSettings released;
  VelocityEstimatorSettings checked;
  checked.support_fraction = 0.5;
  VelocityEstimator without(released), with(checked);
  for (int i = 0; i < 20; ++i) {
    without.Step(kneeling, 0.05);
    with.Step(kneeling, 0.05);
  }
  EXPECT_GT(without.velocity().norm(), 0.5);
  EXPECT_LT(with.velocity().norm(), 1e-6);
  // standing on its feet, the same check lets the legs speak
  RobotState standing = kneeling;
  standing.foot_force.setConstant(117.6 / 4);
  VelocityEstimator on_feet(checked);
  for (int i = 0; i < 20; ++i) on_feet.Step(standing, 0.05);
  EXPECT_NEAR((on_feet.velocity() - without.velocity()).norm(), 0.0, 1e-9);
}

// With noise_period the filter run on 1 ms steps adds the released code's process noise per 50 ms, not per
// step, so one 1 ms sample of the legs moves the estimate far less than the released per-step noise would.
TEST(VelocityEstimatorTest, TheNoisePeriodSpreadsTheProcessNoiseOverTheSteps) {
  RobotState standing;
  standing.joint_position = NominalPose();
  standing.foot_force.setConstant(30);
  standing.accelerometer = Eigen::Vector3d(0, 0, 9.81);
  RobotState moving = standing;
  moving.joint_velocity.setConstant(1.0);
  VelocityEstimatorSettings spread_settings;
  spread_settings.noise_period = 0.05;
  VelocityEstimator per_step((VelocityEstimatorSettings())), spread(spread_settings);
  for (int i = 0; i < 50; ++i) {
    per_step.Step(standing, 0.001);
    spread.Step(standing, 0.001);
  }
  const double fast = per_step.Step(moving, 0.001).norm();
  const double slow = spread.Step(moving, 0.001).norm();
  EXPECT_GT(slow, 0.0);
  EXPECT_GT(fast, 2 * slow);
}

}  // namespace
}  // namespace aprl
