#include "aprl/task/walk_reward.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "aprl/task/reward_functions.h"

namespace aprl {
namespace {

// The speed scale of the velocity bound never drops below this, so a (near) zero target stays defined.
constexpr double kMinVelocityMargin = 0.2;  // m/s
constexpr double kVelocityBoundPower = 1.6;
// Torque change and angular rates are penalised a bit more than linearly: small jitter costs little.
constexpr double kTorqueChangePower = 1.5;
constexpr double kTorqueChangeOffset = 150.0;  // makes the term positive (0.75 at weight 0.005) when smooth
constexpr double kRatePower = 1.4;
constexpr double kRateOffset = 0.5;
constexpr double kPoseOffset = 0.6;
constexpr double kYawChangeSpeedOffset = 0.1;  // m/s: heading keeping pays a little even when standing

}  // namespace

double RewardTerms::total() const { return std::accumulate(values.begin(), values.end(), 0.0); }

double RewardTerms::at(std::string_view name) const {
  for (int i = 0; i < kNumRewardTerms; ++i) {
    if (kRewardTermNames[i] == name) return values[i];
  }
  throw std::out_of_range("no reward term '" + std::string(name) + "'");
}

WalkReward::WalkReward(const RewardSettings& settings, double control_dt)
    // Allowed heading drift per step: a turn of 45° per second.
    : settings_(settings),
      yaw_change_margin_(std::numbers::pi / 4 * control_dt),
      heading_margin_(settings.heading_margin_deg * std::numbers::pi / 180) {
  if (settings_.yaw_change_window < 1)
    throw std::invalid_argument("reward.yaw_change_window must be at least 1");
}

void WalkReward::Reset(const RobotState& state, const EulerAngles& angles) {
  memory_.previous_torque = state.joint_torque;
  memory_.previous_yaw = angles.yaw;
  memory_.yaw_changes.clear();
}

RewardTerms WalkReward::Compute(const RobotState& state, const EulerAngles& angles,
                                const Eigen::Vector3d& observed_velocity,
                                const Eigen::Ref<const Eigen::VectorXf>& action,
                                std::optional<double> heading_error) {
  RewardTerms terms;
  auto& v = terms.values;

  // Speed along the heading (the start one, when held), less reward.lateral_weight × the speed across it,
  // projected on the ground, paid only in proportion to how upright the trunk is.
  const double margin = std::max(settings_.target_velocity, kMinVelocityMargin);
  const double e = heading_error.value_or(0.0);
  const double along = observed_velocity.x() * std::cos(e) - observed_velocity.y() * std::sin(e);
  const double across = observed_velocity.x() * std::sin(e) + observed_velocity.y() * std::cos(e);
  const double forward = (along - settings_.lateral_weight * std::abs(across)) * std::cos(angles.pitch);
  const double upright = (1.0 + UprightCosine(state.orientation)) / 2.0;
  v[0] = settings_.velocity_weight *
         NearQuadraticBound(forward, settings_.target_velocity, margin, kVelocityBoundPower) * upright *
         upright;

  double pose = 1.0;
  const JointVector deviation = state.joint_position - NominalPose();
  for (int j = 0; j < kNumJoints; ++j) pose *= PoseTolerance(deviation[j], kPoseMargin[j % 3]);
  v[1] = -settings_.pose_weight * (kPoseOffset - pose);

  const double torque_change = (state.joint_torque - memory_.previous_torque).norm();
  v[2] =
      -settings_.smooth_torque_weight * (std::pow(torque_change, kTorqueChangePower) - kTorqueChangeOffset);
  v[3] = kRateOffset - settings_.roll_rate_weight * std::pow(std::abs(state.gyro.x()), kRatePower);
  v[4] = kRateOffset - settings_.pitch_rate_weight * std::pow(std::abs(state.gyro.y()), kRatePower);

  // The task's target heading is the current one (forward only), so any yaw change is drift.
  memory_.yaw_changes.push_back(std::abs(WrapAngle(memory_.previous_yaw - angles.yaw)));
  while (static_cast<int>(memory_.yaw_changes.size()) > settings_.yaw_change_window)
    memory_.yaw_changes.pop_front();
  const double mean_change = std::accumulate(memory_.yaw_changes.begin(), memory_.yaw_changes.end(), 0.0) /
                             static_cast<double>(memory_.yaw_changes.size());
  // A held heading is scored by its error, which, unlike a single step's turn, a slow drift cannot hide in.
  const double heading_score = heading_error ? YawChangeScore(std::abs(*heading_error), heading_margin_)
                                             : YawChangeScore(mean_change, yaw_change_margin_);
  v[5] = settings_.yaw_change_weight * std::sqrt(static_cast<double>(settings_.yaw_change_window)) *
         (kYawChangeSpeedOffset + observed_velocity.norm()) * heading_score;

  // The reward_reg baseline's control cost (DESIGN.md §4), on the action as executed.
  v[6] = -settings_.action_cost_weight * action.cwiseMax(-1.0f).cwiseMin(1.0f).cast<double>().squaredNorm();

  memory_.previous_torque = state.joint_torque;
  memory_.previous_yaw = angles.yaw;
  return terms;
}

}  // namespace aprl
