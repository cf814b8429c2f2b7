// The environment check behind `aprl env-check`: builds the simulated Go1 and the walking task, checks that
// the robot stands in the nominal pose, and measures how fast the full task steps (robot + pipeline).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "aprl/robot/robot.h"
#include "aprl/robot/sim_settings.h"
#include "aprl/task/task_settings.h"

namespace aprl {

struct EnvCheckSettings {
  double hold_seconds = 5.0;       // how long the nominal pose (a = 0) is held
  int timing_steps = 2000;         // control steps with uniform random actions for the real-time factor
  double min_trunk_height = 0.20;  // m; the robot stands when its trunk ends inside [min, max] ...
  double max_trunk_height = 0.32;  // m; ... and it never met the fall condition
};

struct EnvCheckReport {
  int obs_dim = 0;
  int action_dim = 0;
  double total_mass_kg = 0;
  double hold_seconds = 0;
  double trunk_height_m = 0;     // at the end of the hold
  bool upright = true;           // the fall condition was never met during the hold
  double max_abs_roll_deg = 0;   // during the hold
  double max_abs_pitch_deg = 0;  // during the hold
  double mean_reward = 0;        // per step during the hold
  double realtime_factor = 0;    // simulated seconds per wall second with random actions
  std::vector<std::string> reward_terms;
  bool stands = false;  // upright and trunk height inside the band
};

// Runs the check. `sim.scene` must be a path this process can open. Deterministic except the timing.
EnvCheckReport RunEnvCheck(const SimSettings& sim, const RobotSettings& robot, const TaskSettings& task,
                           const RewardSettings& reward, uint64_t seed, const EnvCheckSettings& settings);

nlohmann::json ToJson(const EnvCheckReport& report);
// A few readable lines for a terminal.
std::string Summary(const EnvCheckReport& report);
// Why the robot does not stand, or "" when it does.
std::string StandingProblem(const EnvCheckReport& report, const EnvCheckSettings& settings);

}  // namespace aprl
