// Go1WalkTask against a scripted fake robot: pipeline wiring, observation bookkeeping, episode ends and
// save/restore, independent of the physics.
#include "aprl/task/go1_walk_task.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "aprl/core/error.h"

namespace aprl {
namespace {

// A robot that reaches every set-point at once and reports a scripted roll and velocity.
class FakeRobot : public Robot {
 public:
  RobotState Reset(const JointVector& pose) override {
    ++resets;
    RobotState s;
    s.joint_position = pose;
    s.joint_torque.setConstant(1.0);
    s.orientation = Orientation();
    return s;
  }
  RobotState Act(const JointVector& target) override {
    last_target = target;
    RobotState s;
    s.joint_position = target;
    s.joint_torque = 0.5 * target;
    s.body_velocity = {1.5, 0.1, 0.0};
    s.reference_velocity = reference_velocity;
    s.orientation = Orientation();
    return s;
  }
  // Roll about x after yaw about z, as the task's XYZ convention composes them.
  Eigen::Vector4d Orientation() const {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    return {q.w(), q.x(), q.y(), q.z()};
  }
  double control_dt() const override { return 0.05; }
  std::optional<Eigen::Vector2d> ground_position() const override { return position; }

  std::optional<Eigen::Vector2d> position;  // m, the ground position the task reads when it asks
  double roll = 0;                          // rad, reported by the next Act
  double yaw = 0;                           // rad, reported by the next Reset or Act
  Eigen::Vector3d reference_velocity = RobotState{}.reference_velocity;  // reported by the next Act
  int resets = 0;
  JointVector last_target = JointVector::Zero();
};

Eigen::VectorXf Constant(float a) { return Eigen::VectorXf::Constant(kActionDim, a); }

JointVector Segment(const Eigen::VectorXf& obs, int start) {
  return obs.segment<kNumJoints>(start).cast<double>();
}

TEST(Go1WalkTaskTest, ResetObservationIsNominalPoseAtRest) {
  FakeRobot robot;
  TaskSettings settings;
  settings.velocity_noise_std = 0;
  Go1WalkTask task(robot, settings, RewardSettings{}, 0.05, 1);
  const Eigen::VectorXf obs = task.Reset();
  ASSERT_EQ(obs.size(), ObservationDim(settings.hold_heading));
  EXPECT_EQ(robot.resets, 1);
  EXPECT_LT((Segment(obs, kObsJointPosition) - NominalPose()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((Segment(obs, kObsPreviousTarget) - NominalPose()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(obs.segment<3>(kObsBodyVelocity), Eigen::Vector3f::Zero());
}

TEST(Go1WalkTaskTest, StepSendsFilteredTargetAndShowsCommandedOne) {
  FakeRobot robot;
  Go1WalkTask task(robot, TaskSettings{}, RewardSettings{}, 0.05, 1);
  task.Reset();
  const StepResult r = task.Step(Constant(1.0f));
  const JointVector expected_target =
      0.6389455251590224 * JointUpperLimits() + 0.3610544748409776 * NominalPose();
  EXPECT_LT((robot.last_target - expected_target).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(r.diagnostics.joint_target, robot.last_target);
  // The observation's previous target is the pre-filter command of the action just executed.
  EXPECT_LT((Segment(r.observation, kObsPreviousTarget) - JointUpperLimits()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_DOUBLE_EQ(r.diagnostics.forward_velocity, 1.5);  // noiseless
  EXPECT_NE(r.observation[kObsBodyVelocity], 1.5f);       // noisy
  EXPECT_EQ(task.episode_step(), 1);
}

TEST(Go1WalkTaskTest, AnOutsideReferenceIsWhatTheDiagnosticsReportAndTheAgentStillSeesItsEstimate) {
  FakeRobot robot;
  robot.reference_velocity = {0.4, 0.0, 0.0};  // an odometry stream beside the robot's 1.5 m/s estimate
  TaskSettings settings;
  settings.velocity_noise_std = 0;
  Go1WalkTask task(robot, settings, RewardSettings{}, 0.05, 1);
  task.Reset();
  const StepResult r = task.Step(Constant(0.0f));
  EXPECT_DOUBLE_EQ(r.diagnostics.forward_velocity, 0.4);
  EXPECT_FLOAT_EQ(r.observation[kObsBodyVelocity], 1.5f);
  EXPECT_GT(r.reward_terms.at("velocity"), 25.0);  // the reward is the estimate's, as the agent sees it
}

TEST(Go1WalkTaskTest, RewardIsSumOfNamedTerms) {
  FakeRobot robot;
  Go1WalkTask task(robot, TaskSettings{}, RewardSettings{}, 0.05, 1);
  task.Reset();
  const StepResult r = task.Step(Constant(0.0f));
  double sum = 0;
  for (int i = 0; i < kNumRewardTerms; ++i) sum += r.reward_terms.values[i];
  EXPECT_DOUBLE_EQ(r.reward, sum);
  EXPECT_NEAR(r.reward_terms.at("pose"), 0.8, 1e-12);
  EXPECT_GT(r.reward_terms.at("velocity"), 25.0);  // 1.5 m/s forward plus noise
}

TEST(Go1WalkTaskTest, ActionCostSeesThePolicyAction) {
  FakeRobot robot;
  RewardSettings reward;
  reward.action_cost_weight = 0.5;
  Go1WalkTask task(robot, TaskSettings{}, reward, 0.05, 1);
  task.Reset();
  const StepResult r = task.Step(Constant(0.5f));
  EXPECT_NEAR(r.reward_terms.at("action_cost"), -0.5 * kActionDim * 0.25, 1e-6);
  EXPECT_DOUBLE_EQ(r.reward, r.reward_terms.total());
}

TEST(Go1WalkTaskTest, FallTerminates) {
  FakeRobot robot;
  Go1WalkTask task(robot, TaskSettings{}, RewardSettings{}, 0.05, 1);
  task.Reset();
  robot.roll = 29 * std::numbers::pi / 180;
  EXPECT_FALSE(task.Step(Constant(0.0f)).terminated);
  robot.roll = -31 * std::numbers::pi / 180;
  const StepResult r = task.Step(Constant(0.0f));
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_NEAR(r.diagnostics.roll, robot.roll, 1e-12);
}

TEST(Go1WalkTaskTest, TruncatesAfterMaxEpisodeSteps) {
  FakeRobot robot;
  TaskSettings settings;
  settings.max_episode_steps = 3;
  Go1WalkTask task(robot, settings, RewardSettings{}, 0.05, 1);
  for (int episode = 0; episode < 2; ++episode) {
    task.Reset();
    EXPECT_FALSE(task.Step(Constant(0.0f)).truncated);
    EXPECT_FALSE(task.Step(Constant(0.0f)).truncated);
    EXPECT_TRUE(task.Step(Constant(0.0f)).truncated);
  }
}

TEST(Go1WalkTaskTest, NeverTruncatesWithoutLimit) {
  FakeRobot robot;
  Go1WalkTask task(robot, TaskSettings{}, RewardSettings{}, 0.05, 1);
  task.Reset();
  for (int i = 0; i < 100; ++i) ASSERT_FALSE(task.Step(Constant(0.0f)).truncated);
}

TEST(Go1WalkTaskTest, MisuseThrows) {
  FakeRobot robot;
  Go1WalkTask task(robot, TaskSettings{}, RewardSettings{}, 0.05, 1);
  EXPECT_THROW(task.Step(Constant(0.0f)), std::logic_error);
  task.Reset();
  EXPECT_THROW(task.Step(Eigen::VectorXf::Zero(5)), std::invalid_argument);
  EXPECT_THROW(Go1WalkTask(robot, TaskSettings{}, RewardSettings{}, 0.02, 1), std::invalid_argument);
}

TEST(Go1WalkTaskTest, SeedsGiveDifferentNoise) {
  FakeRobot robot;
  Go1WalkTask a(robot, TaskSettings{}, RewardSettings{}, 0.05, 1);
  Go1WalkTask b(robot, TaskSettings{}, RewardSettings{}, 0.05, 1);
  Go1WalkTask c(robot, TaskSettings{}, RewardSettings{}, 0.05, 2);
  const Eigen::VectorXf oa = a.Reset();
  EXPECT_EQ(oa, b.Reset());
  EXPECT_NE(oa, c.Reset());
}

TEST(Go1WalkTaskTest, RestoredStateContinuesBitForBit) {
  FakeRobot robot;
  RewardSettings reward;
  reward.yaw_change_window = 3;
  Go1WalkTask task(robot, TaskSettings{}, reward, 0.05, 7);
  task.Reset();
  auto action = [](int i) {
    return Eigen::VectorXf::LinSpaced(kActionDim, -1.0f, 1.0f) * std::sin(0.7f * i);
  };
  for (int i = 0; i < 5; ++i) task.Step(action(i));
  const std::vector<double> saved = task.SaveState();
  std::vector<StepResult> first;
  for (int i = 5; i < 10; ++i) first.push_back(task.Step(action(i)));

  Go1WalkTask other(robot, TaskSettings{}, reward, 0.05, 99);
  other.RestoreState(saved);
  EXPECT_EQ(other.episode_step(), 5);
  for (int i = 5; i < 10; ++i) {
    const StepResult r = other.Step(action(i));
    EXPECT_EQ(r.observation, first[i - 5].observation) << i;
    EXPECT_EQ(r.reward, first[i - 5].reward) << i;
    EXPECT_EQ(r.diagnostics.joint_target, first[i - 5].diagnostics.joint_target) << i;
  }
  EXPECT_EQ(other.SaveState(), task.SaveState());
}

TEST(Go1WalkTaskTest, AHeldHeadingIsTheOneAtReset) {
  FakeRobot robot;
  TaskSettings settings;
  settings.velocity_noise_std = 0;
  settings.hold_heading = true;
  Go1WalkTask task(robot, settings, RewardSettings{}, 0.05, 1);
  robot.yaw = 0.5;
  const Eigen::VectorXf reset = task.Reset();
  ASSERT_EQ(reset.size(), 61);
  EXPECT_NEAR(reset[kObsHeading], 0.0, 1e-6);
  robot.yaw = 0.8;
  const StepResult turned = task.Step(Constant(0));
  EXPECT_NEAR(turned.observation[kObsHeading], 0.3, 1e-6);

  // The start heading is part of the saved state: a restored task measures the error from it.
  const std::vector<double> saved = task.SaveState();
  Go1WalkTask other(robot, settings, RewardSettings{}, 0.05, 2);
  other.RestoreState(saved);
  robot.yaw = 0.6;
  EXPECT_NEAR(other.Step(Constant(0)).observation[kObsHeading], 0.1, 1e-6);
  // A state of layout 1 (before the start yaw and position were saved) still loads, with a start yaw of 0.
  std::vector<double> layout1 = saved;
  layout1[0] = 1;
  layout1.resize(layout1.size() - 4);
  other.RestoreState(layout1);
  EXPECT_NEAR(other.Step(Constant(0)).observation[kObsHeading], 0.6, 1e-6);
}

TEST(Go1WalkTaskTest, AHeldHeadingAimsAtThePathAheadWhereThePositionIsKnown) {
  FakeRobot robot;
  TaskSettings settings;
  settings.velocity_noise_std = 0;
  settings.path_lookahead = 2.0;
  Go1WalkTask task(robot, settings, RewardSettings{}, 0.05, 1);
  robot.position = Eigen::Vector2d(1.0, 2.0);
  robot.yaw = 0.5;
  task.Reset();
  // 3 m along the start heading and 0.25 m to its left: the target turns right by atan(0.25 / 2).
  const Eigen::Vector2d along(std::cos(0.5), std::sin(0.5));
  const Eigen::Vector2d left(-std::sin(0.5), std::cos(0.5));
  robot.position = Eigen::Vector2d(1.0, 2.0) + 3.0 * along + 0.25 * left;
  const double turn = std::atan2(0.25, 2.0);
  EXPECT_NEAR(task.Step(Constant(0)).observation[kObsHeading], turn, 1e-6);
  robot.yaw = 0.5 - turn;  // heading for the path: no error
  EXPECT_NEAR(task.Step(Constant(0)).observation[kObsHeading], 0.0, 1e-6);

  // The path's start is saved state: a restored task aims at the same axis, a layout-2 state (before it
  // was saved) holds the start heading.
  const std::vector<double> saved = task.SaveState();
  Go1WalkTask other(robot, settings, RewardSettings{}, 0.05, 2);
  other.RestoreState(saved);
  EXPECT_NEAR(other.Step(Constant(0)).observation[kObsHeading], 0.0, 1e-6);
  std::vector<double> layout2 = saved;
  layout2[0] = 2;
  layout2.resize(layout2.size() - 3);
  other.RestoreState(layout2);
  EXPECT_NEAR(other.Step(Constant(0)).observation[kObsHeading], -turn, 1e-6);

  // Far off the line the correction stops at 10°: the robot is not sent back across.
  robot.position = Eigen::Vector2d(1.0, 2.0) + 3.0 * along + 4.0 * left;
  robot.yaw = 0.5;
  EXPECT_NEAR(task.Step(Constant(0)).observation[kObsHeading], 10 * std::numbers::pi / 180, 1e-6);

  // Without a lookahead, or without a measured position, the start heading is held.
  settings.path_lookahead = 0;
  Go1WalkTask start_heading(robot, settings, RewardSettings{}, 0.05, 3);
  robot.yaw = 0.5;
  start_heading.Reset();
  robot.position = Eigen::Vector2d(0.0, 5.0);
  robot.yaw = 0.6;
  EXPECT_NEAR(start_heading.Step(Constant(0)).observation[kObsHeading], 0.1, 1e-6);
  settings.path_lookahead = 2.0;
  robot.position.reset();
  Go1WalkTask unmeasured(robot, settings, RewardSettings{}, 0.05, 4);
  robot.yaw = 0.5;
  unmeasured.Reset();
  robot.yaw = 0.6;
  EXPECT_NEAR(unmeasured.Step(Constant(0)).observation[kObsHeading], 0.1, 1e-6);
}

TEST(Go1WalkTaskTest, RestoreRejectsBadState) {
  FakeRobot robot;
  Go1WalkTask task(robot, TaskSettings{}, RewardSettings{}, 0.05, 7);
  task.Reset();
  std::vector<double> state = task.SaveState();
  const std::vector<double> good = state;
  state.pop_back();
  state.pop_back();
  EXPECT_THROW(task.RestoreState(state), InputError);
  state = good;
  state.push_back(0.0);
  EXPECT_THROW(task.RestoreState(state), InputError);
  state = good;
  state[0] = 42;
  EXPECT_THROW(task.RestoreState(state), InputError);
  EXPECT_EQ(task.SaveState(), good);  // unchanged by the failed restores
}

}  // namespace
}  // namespace aprl
