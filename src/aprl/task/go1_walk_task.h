// The Go1 walking task: turns policy actions into joint set-points for a Robot, and the robot's readings
// into observations, rewards and episode ends (spec §2-§5). The same task drives the simulated and real Go1.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "aprl/core/random.h"
#include "aprl/robot/robot.h"
#include "aprl/task/action_pipeline.h"
#include "aprl/task/observation.h"
#include "aprl/task/task_settings.h"
#include "aprl/task/walk_reward.h"

namespace aprl {

// What a step shows besides the agent's view: noiseless values for logging and evaluation.
struct StepDiagnostics {
  // m/s, body-frame x velocity without noise: the truth in simulation; on the real robot the odometry's
  // where a stream runs, else the robot's own estimate
  double forward_velocity = 0;
  double roll = 0;                                 // rad, current
  double pitch = 0;                                // rad, current
  JointVector joint_target = JointVector::Zero();  // set-point sent to the robot (filtered and clipped)
};

struct StepResult {
  Eigen::VectorXf observation;  // ObservationDim(task.hold_heading) values, after the step
  double reward = 0;            // sum of reward_terms
  RewardTerms reward_terms;     // named as kRewardTermNames
  bool terminated = false;      // the robot fell: the episode ends with no value after it
  bool truncated = false;       // max_episode_steps reached without a fall: the episode is cut, not ended
  StepDiagnostics diagnostics;
};

class Go1WalkTask {
 public:
  // `robot` must outlive the task and have the control period `control_dt`; the observation noise is drawn
  // from Rng(seed, "task.velocity_noise").
  Go1WalkTask(Robot& robot, const TaskSettings& task, const RewardSettings& reward, double control_dt,
              uint64_t seed);

  // Starts an episode: the robot at rest in the nominal pose, the filter and the reward memories fresh.
  Eigen::VectorXf Reset();
  // One control step with `action` (kActionDim values in [−1, 1], clipped otherwise). Call Reset first, and
  // again after a step that terminated or truncated.
  StepResult Step(const Eigen::Ref<const Eigen::VectorXf>& action);

  // Every mutable value (filter histories, previous target, torque and yaw, step counter, noise generator)
  // as numbers, so a checkpointed run continues bit for bit. The robot's state is saved separately.
  std::vector<double> SaveState() const;
  // Restores what SaveState returned (for a task with the same settings); throws InputError otherwise.
  void RestoreState(const std::vector<double>& state);

  int episode_step() const { return episode_step_; }
  int observation_dim() const { return ObservationDim(settings_.hold_heading); }
  const RobotState& robot_state() const { return robot_state_; }
  double control_dt() const { return control_dt_; }
  const ActionPipeline& action_pipeline() const { return pipeline_; }

 private:
  Eigen::Vector3d ObservedVelocity(const RobotState& state);
  // wrap(yaw − TargetYaw()) when the task holds its heading; nothing otherwise.
  std::optional<double> HeadingError(const EulerAngles& angles) const;
  // The held heading: the start yaw, turned towards the start path's axis with task.path_lookahead.
  double TargetYaw() const;

  Robot& robot_;
  const TaskSettings settings_;
  const double control_dt_;
  ActionPipeline pipeline_;
  WalkReward reward_;
  Rng noise_rng_;
  bool started_ = false;
  int episode_step_ = 0;
  // q_cmd of the last executed action: the observation's "previous joint target".
  JointVector previous_target_ = NominalPose();
  double start_yaw_ = 0;                           // rad, the heading held with task.hold_heading
  std::optional<Eigen::Vector2d> start_position_;  // m, where the episode's path starts (if measured)
  RobotState robot_state_;
};

}  // namespace aprl
