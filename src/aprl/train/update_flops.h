// Matrix-product FLOPs of the learners' updates with given layer sizes, for the benchmark's achieved
// GFLOP/s: what each step multiplies, counted from the layer widths (element-wise work is not counted).
#pragma once

#include "aprl/agent/agent_settings.h"

namespace aprl {

// One critic step of the learner settings.algorithm names (DroQ: targets and critics on a batch; CrossQ:
// the joint pass over two batches).
double CriticUpdateFlops(int obs_dim, int action_dim, const AgentSettings& settings);
// One environment step of updates: utd critic steps, the actor's a', the actor and temperature steps (per
// environment step: CrossQ's come every policy_delay critic steps), the dynamics step.
double EnvStepFlops(int obs_dim, int action_dim, const AgentSettings& settings);

}  // namespace aprl
