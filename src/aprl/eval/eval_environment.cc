#include "aprl/eval/eval_environment.h"

#include "aprl/train/run_action_limits.h"

namespace aprl {
namespace {

SimSettings Resolved(SimSettings sim) {
  sim.scene = ResolveDataPath(sim.scene).string();
  return sim;
}

TaskSettings WithoutEpisodeLimit(TaskSettings task) {
  task.max_episode_steps = 0;
  return task;
}

}  // namespace

EvalEnvironment::EvalEnvironment(const Config& config, uint64_t seed)
    : robot(Resolved(config.sim), config.robot, seed),
      task(robot, WithoutEpisodeLimit(config.task), config.reward, config.robot.control_dt, seed),
      // the method's action space (restricted's box) applies as in training
      limits(RunActionLimits(config.limits, task.action_pipeline().rescale())) {}

}  // namespace aprl
