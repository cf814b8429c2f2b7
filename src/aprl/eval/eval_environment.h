// The simulated Go1, walking task and action space that an evaluation or a video runs a policy in: the
// config's, with no episode limit (the caller decides when an episode ends) and its own generators.
#pragma once

#include <cstdint>

#include "aprl/agent/agent.h"
#include "aprl/limits/action_limits.h"
#include "aprl/robot/mujoco_go1.h"
#include "aprl/task/go1_walk_task.h"
#include "aprl/train/config.h"

namespace aprl {

struct EvalEnvironment {
  // Pushes and observation noise come from `seed`.
  EvalEnvironment(const Config& config, uint64_t seed);
  EvalEnvironment(const EvalEnvironment&) = delete;  // the task holds a reference to the robot
  EvalEnvironment& operator=(const EvalEnvironment&) = delete;

  // One control step with the agent's deterministic action, executed inside the method's action space.
  StepResult Step(Agent& agent, const Eigen::VectorXf& observation) {
    return task.Step(limits.Executed(agent.DeterministicAction(observation)));
  }

  MujocoGo1 robot;
  Go1WalkTask task;
  ActionLimits limits;
};

}  // namespace aprl
