// A first evaluation of a trained policy on the simulated Go1: the deterministic action tanh(μ) from a fixed
// start for a fixed time, the mean forward velocity and the falls (after a fall the robot is reset and the
// clock keeps running). Part 4's scenario protocol builds on it.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "aprl/agent/droq_agent.h"
#include "aprl/train/config.h"

namespace aprl {

struct PolicyEvalResult {
  double seconds = 0;                    // simulated time
  int64_t steps = 0;                     // control steps
  double mean_forward_velocity_mps = 0;  // true body-frame forward velocity, mean over all steps
  double distance_m = 0;                 // forward distance covered (world x), summed over episodes
  int64_t falls = 0;
};

// Runs the policy of `agent` in the robot and task of `config` (its own generators, from run.seed + 1 so
// evaluation never shares a stream with training).
PolicyEvalResult EvaluatePolicy(const Config& config, DroqAgent& agent, double seconds);

nlohmann::json ToJson(const PolicyEvalResult& result);
std::string Summary(const PolicyEvalResult& result);

}  // namespace aprl
