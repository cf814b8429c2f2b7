#include "aprl/eval/env_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "aprl/core/random.h"
#include "aprl/robot/mujoco_go1.h"
#include "aprl/task/go1_walk_task.h"
#include "aprl/task/termination.h"

namespace aprl {
namespace {

double Degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

// Simulated seconds per wall second over `steps` control steps of uniform random actions, resetting after
// every fall, so the number includes resets as training sees them.
double MeasureRealtimeFactor(MujocoGo1& robot, Go1WalkTask& task, uint64_t seed, int steps) {
  Rng rng(seed, "env_check.actions");
  Eigen::VectorXf action(kActionDim);
  task.Reset();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    for (float& a : action) a = static_cast<float>(rng.Uniform(-1.0, 1.0));
    const StepResult result = task.Step(action);
    if (result.terminated || result.truncated) task.Reset();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return steps * robot.control_dt() / std::max(wall, 1e-9);
}

}  // namespace

EnvCheckReport RunEnvCheck(const SimSettings& sim, const RobotSettings& robot_settings,
                           const TaskSettings& task_settings, const RewardSettings& reward, uint64_t seed,
                           const EnvCheckSettings& settings) {
  MujocoGo1 robot(sim, robot_settings, seed);
  Go1WalkTask task(robot, task_settings, reward, robot_settings.control_dt, seed);

  EnvCheckReport report;
  report.obs_dim = static_cast<int>(task.Reset().size());
  report.action_dim = kActionDim;
  report.total_mass_kg = robot.total_mass();
  for (std::string_view name : kRewardTermNames) report.reward_terms.emplace_back(name);

  const int hold_steps =
      std::max(1, static_cast<int>(std::lround(settings.hold_seconds / robot.control_dt())));
  const Eigen::VectorXf nominal = Eigen::VectorXf::Zero(kActionDim);
  double reward_sum = 0;
  for (int i = 0; i < hold_steps; ++i) {
    // Held through a fall too: the final height then shows where the robot ended up.
    const StepResult result = task.Step(nominal);
    report.upright = report.upright && !result.terminated;
    report.max_abs_roll_deg = std::max(report.max_abs_roll_deg, std::abs(Degrees(result.diagnostics.roll)));
    report.max_abs_pitch_deg =
        std::max(report.max_abs_pitch_deg, std::abs(Degrees(result.diagnostics.pitch)));
    reward_sum += result.reward;
  }
  report.hold_seconds = hold_steps * robot.control_dt();
  report.trunk_height_m = robot.trunk_position().z();
  report.mean_reward = reward_sum / hold_steps;
  report.stands = StandingProblem(report, settings).empty();

  report.realtime_factor = MeasureRealtimeFactor(robot, task, seed, settings.timing_steps);
  return report;
}

nlohmann::json ToJson(const EnvCheckReport& r) {
  return {{"obs_dim", r.obs_dim},
          {"action_dim", r.action_dim},
          {"total_mass_kg", r.total_mass_kg},
          {"hold_seconds", r.hold_seconds},
          {"trunk_height_m", r.trunk_height_m},
          {"upright", r.upright},
          {"max_abs_roll_deg", r.max_abs_roll_deg},
          {"max_abs_pitch_deg", r.max_abs_pitch_deg},
          {"mean_reward", r.mean_reward},
          {"realtime_factor", r.realtime_factor},
          {"reward_terms", r.reward_terms},
          {"stands", r.stands}};
}

std::string Summary(const EnvCheckReport& r) {
  std::ostringstream out;
  out << "observation " << r.obs_dim << " values, action " << r.action_dim << " values, robot mass "
      << r.total_mass_kg << " kg\n"
      << "nominal pose held " << r.hold_seconds << " s: trunk height " << r.trunk_height_m << " m, "
      << (r.upright ? "upright" : "FELL") << " (max |roll| " << r.max_abs_roll_deg << "°, max |pitch| "
      << r.max_abs_pitch_deg << "°), mean reward " << r.mean_reward << " per step\n"
      << "speed with random actions: " << r.realtime_factor << "× real time\n"
      << "reward terms:";
  for (const std::string& name : r.reward_terms) out << " " << name;
  out << "\n" << (r.stands ? "the robot stands" : "the robot does NOT stand") << "\n";
  return out.str();
}

std::string StandingProblem(const EnvCheckReport& r, const EnvCheckSettings& settings) {
  std::ostringstream out;
  if (!r.upright) {
    out << "the robot met the fall condition while holding the nominal pose (max |roll| "
        << r.max_abs_roll_deg << "°, max |pitch| " << r.max_abs_pitch_deg << "°)";
  } else if (r.trunk_height_m < settings.min_trunk_height || r.trunk_height_m > settings.max_trunk_height) {
    out << "the trunk ended at " << r.trunk_height_m << " m, outside the standing band ["
        << settings.min_trunk_height << ", " << settings.max_trunk_height
        << "] m (check the PD gains, torque limits and the scene)";
  }
  return out.str();
}

}  // namespace aprl
