// The trainer tests' run: small enough for CI.
#pragma once

#include "aprl/train/config.h"

namespace aprl {

// A run small enough for CI: small layers, utd 2, the released code's 5 ms physics step.
inline Config SmallRun(int steps, Config c = LoadConfig({}, {})) {
  c.train.steps = steps;
  c.train.start_training = 100;
  c.train.log_every = 50;
  c.train.checkpoint_every = 100;
  c.train.eval_seconds = 0;
  c.agent.droq.common.utd = 2;
  c.agent.droq.common.batch_size = 32;
  c.agent.droq.common.actor_hidden = c.agent.droq.common.critic_hidden = c.agent.dynamics_hidden = {32, 32};
  c.agent.crossq.common.batch_size = 32;
  c.agent.crossq.common.actor_hidden = c.agent.crossq.common.critic_hidden = {32, 32};
  c.agent.crossq.renorm_warmup = 20;
  c.agent.replay_capacity = 1000;
  c.sim.physics_dt = 0.005;
  c.limits.growth_steps = 200;
  return c;
}

}  // namespace aprl
