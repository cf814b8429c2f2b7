// Go1WalkTask on the simulated Go1: reproducibility from the seed, a full checkpoint round trip (task and
// robot state) and standing in the nominal pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "aprl/core/random.h"
#include "aprl/robot/mujoco_go1.h"
#include "aprl/task/go1_walk_task.h"

namespace aprl {
namespace {

SimSettings FlatScene() {
  SimSettings sim;
  sim.scene = std::string(APRL_SOURCE_DIR) + "/assets/go1/scene_flat.xml";
  return sim;
}

// What a run produces: every observation and reward, concatenated.
struct Trace {
  std::vector<float> observations;
  std::vector<double> rewards;
  int falls = 0;
  bool operator==(const Trace&) const = default;
};

void RunRandom(Go1WalkTask& task, Rng& actions, int steps, Trace& trace) {
  Eigen::VectorXf action(kActionDim);
  for (int i = 0; i < steps; ++i) {
    for (float& a : action) a = static_cast<float>(actions.Uniform(-1.0, 1.0));
    const StepResult r = task.Step(action);
    trace.observations.insert(trace.observations.end(), r.observation.begin(), r.observation.end());
    trace.rewards.push_back(r.reward);
    if (r.terminated || r.truncated) {
      ++trace.falls;
      const Eigen::VectorXf obs = task.Reset();
      trace.observations.insert(trace.observations.end(), obs.begin(), obs.end());
    }
  }
}

Trace RunFromSeed(uint64_t seed, int steps) {
  MujocoGo1 robot(FlatScene(), RobotSettings{}, seed);
  Go1WalkTask task(robot, TaskSettings{}, RewardSettings{}, RobotSettings{}.control_dt, seed);
  Rng actions(seed, "test.actions");
  Trace trace;
  const Eigen::VectorXf obs = task.Reset();
  trace.observations.assign(obs.begin(), obs.end());
  RunRandom(task, actions, steps, trace);
  return trace;
}

TEST(Go1WalkTaskMujocoTest, SameSeedIsBitIdenticalOtherSeedDiffers) {
  const Trace a = RunFromSeed(3, 500);
  const Trace b = RunFromSeed(3, 500);
  EXPECT_TRUE(a == b);
  // Another seed differs from the start (noise, pushes, actions); a short run is enough to see it.
  const Trace c = RunFromSeed(4, 20);
  EXPECT_FALSE(std::equal(c.observations.begin(), c.observations.end(), a.observations.begin()));
  EXPECT_GT(a.falls, 0);  // random actions make it fall, so resets are part of what is compared
  for (float x : a.observations) ASSERT_TRUE(std::isfinite(x));
}

TEST(Go1WalkTaskMujocoTest, CheckpointOfTaskAndRobotContinuesBitForBit) {
  MujocoGo1 robot(FlatScene(), RobotSettings{}, 5);
  Go1WalkTask task(robot, TaskSettings{}, RewardSettings{}, 0.05, 5);
  Rng actions(5, "test.actions");
  Trace before;
  task.Reset();
  RunRandom(task, actions, 60, before);
  const std::vector<double> task_state = task.SaveState();
  const std::vector<double> robot_state = robot.SaveState();
  const Rng::State action_state = actions.state();
  Trace expected;
  RunRandom(task, actions, 100, expected);

  MujocoGo1 other_robot(FlatScene(), RobotSettings{}, 77);
  Go1WalkTask other(other_robot, TaskSettings{}, RewardSettings{}, 0.05, 77);
  other_robot.RestoreState(robot_state);
  other.RestoreState(task_state);
  actions.set_state(action_state);
  Trace resumed;
  RunRandom(other, actions, 100, resumed);
  EXPECT_TRUE(resumed == expected);
}

TEST(Go1WalkTaskMujocoTest, NominalPoseStandsWithRewardNearStandingValue) {
  MujocoGo1 robot(FlatScene(), RobotSettings{}, 0);
  RewardSettings released;  // the released reward, whose standing value spec §4 gives
  released.lateral_weight = 0;
  Go1WalkTask task(robot, TaskSettings{}, released, 0.05, 0);
  task.Reset();
  double late_reward = 0;
  for (int i = 0; i < 60; ++i) {
    const StepResult r = task.Step(Eigen::VectorXf::Zero(kActionDim));
    ASSERT_FALSE(r.terminated) << "fell at step " << i;
    EXPECT_LT((r.diagnostics.joint_target - NominalPose()).cwiseAbs().maxCoeff(), 1e-12);
    if (i >= 40) late_reward += r.reward / 20;
  }
  const double height = robot.trunk_position().z();
  EXPECT_GT(height, 0.20);
  EXPECT_LT(height, 0.32);
  // Settled: about 3.3 per step (spec §4); the sag from the nominal pose costs a little pose reward.
  EXPECT_NEAR(late_reward, 3.4, 0.5);
}

}  // namespace
}  // namespace aprl
