// The walking reward of spec §4: forward speed × uprightness, pose, smooth torque, roll and pitch rates and
// heading keeping, plus an optional quadratic action cost. Each term is reported by name; the reward is their
// plain sum (no clipping).
#pragma once

#include <Eigen/Core>
#include <array>
#include <deque>
#include <optional>
#include <string_view>

#include "aprl/robot/go1_constants.h"
#include "aprl/robot/robot.h"
#include "aprl/task/orientation.h"
#include "aprl/task/task_settings.h"

namespace aprl {

inline constexpr int kNumRewardTerms = 7;
inline constexpr std::array<std::string_view, kNumRewardTerms> kRewardTermNames = {
    "velocity", "pose", "smooth_torque", "roll_rate", "pitch_rate", "yaw_change", "action_cost"};

// Per-joint-type tolerance around the nominal pose before the pose term starts to drop (hip, thigh, calf).
inline constexpr std::array<double, 3> kPoseMargin = {0.2, 0.4, 0.4};  // rad

// One step's terms, in the order of kRewardTermNames.
struct RewardTerms {
  std::array<double, kNumRewardTerms> values{};

  double total() const;
  // The term called `name`; throws std::out_of_range for an unknown name.
  double at(std::string_view name) const;
};

// The memories that the reward keeps between steps: the torque-change and yaw-change terms compare with the
// previous step.
struct RewardMemory {
  JointVector previous_torque = JointVector::Zero();  // N·m
  double previous_yaw = 0;                            // rad
  std::deque<double> yaw_changes;                     // the latest window of |Δyaw|, oldest first
};

class WalkReward {
 public:
  WalkReward(const RewardSettings& settings, double control_dt);

  // Starts an episode from the reading at reset (its torques and yaw are the first "previous" values).
  void Reset(const RobotState& state, const EulerAngles& angles);
  // The terms after one control step; `observed_velocity` is the noisy body velocity the agent sees and
  // `action` the policy action of the step (clipped to [−1, 1] for the action cost, as the task executes it).
  // With a `heading_error` (wrap(yaw − start yaw), rad) the speed that pays is the one along the start
  // heading, and the heading term scores that error instead of the last steps' yaw change.
  RewardTerms Compute(const RobotState& state, const EulerAngles& angles,
                      const Eigen::Vector3d& observed_velocity,
                      const Eigen::Ref<const Eigen::VectorXf>& action,
                      std::optional<double> heading_error = std::nullopt);

  const RewardMemory& memory() const { return memory_; }
  void set_memory(const RewardMemory& memory) { memory_ = memory; }
  int yaw_change_window() const { return settings_.yaw_change_window; }

 private:
  const RewardSettings settings_;
  const double yaw_change_margin_;  // rad per control step
  const double heading_margin_;     // rad
  RewardMemory memory_;
};

}  // namespace aprl
