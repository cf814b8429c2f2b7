#include "aprl/eval/policy_eval.h"

#include <cmath>
#include <cstdio>

#include "aprl/robot/mujoco_go1.h"
#include "aprl/task/go1_walk_task.h"
#include "aprl/train/run_action_limits.h"

namespace aprl {

PolicyEvalResult EvaluatePolicy(const Config& config, DroqAgent& agent, double seconds) {
  SimSettings sim = config.sim;
  sim.scene = ResolveDataPath(sim.scene).string();
  const uint64_t seed = static_cast<uint64_t>(config.run.seed) + 1;
  MujocoGo1 robot(sim, config.robot, seed);
  Go1WalkTask task(robot, config.task, config.reward, config.robot.control_dt, seed);
  // The method's action space (restricted's box) applies at evaluation as in training.
  const ActionLimits limits = RunActionLimits(config.limits, task.action_pipeline().rescale());
  PolicyEvalResult result;
  const int64_t steps = std::llround(seconds / config.robot.control_dt);
  Eigen::VectorXf observation = task.Reset();
  double velocity_sum = 0, start_x = robot.trunk_position().x();
  for (int64_t i = 0; i < steps; ++i) {
    const StepResult step = task.Step(limits.Executed(agent.DeterministicAction(observation)));
    velocity_sum += step.diagnostics.forward_velocity;
    observation = step.observation;
    if (step.terminated || step.truncated) {
      result.distance_m += robot.trunk_position().x() - start_x;
      if (step.terminated) ++result.falls;
      observation = task.Reset();
      start_x = robot.trunk_position().x();
    }
  }
  result.distance_m += robot.trunk_position().x() - start_x;
  result.steps = steps;
  result.seconds = static_cast<double>(steps) * config.robot.control_dt;
  result.mean_forward_velocity_mps = steps > 0 ? velocity_sum / static_cast<double>(steps) : 0;
  return result;
}

nlohmann::json ToJson(const PolicyEvalResult& r) {
  return {{"seconds", r.seconds},
          {"steps", r.steps},
          {"mean_forward_velocity_mps", r.mean_forward_velocity_mps},
          {"distance_m", r.distance_m},
          {"falls", r.falls}};
}

std::string Summary(const PolicyEvalResult& r) {
  char text[160];
  std::snprintf(text, sizeof(text),
                "%.0f s deterministic: mean forward velocity %.3f m/s, %.2f m covered, %lld falls", r.seconds,
                r.mean_forward_velocity_mps, r.distance_m, static_cast<long long>(r.falls));
  return text;
}

}  // namespace aprl
