#include "aprl/task/go1_walk_task.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "aprl/core/error.h"
#include "aprl/task/orientation.h"
#include "aprl/task/termination.h"

namespace aprl {
namespace {

// Bumped whenever the layout of SaveState changes, so an old checkpoint is refused instead of misread.
// Layout 3 appends the path's start position, layout 2 the start yaw; layouts 1 and 2 still load (start yaw
// 0 for layout 1, no start position, so the start heading is held, for both).
constexpr double kStateLayoutVersion = 3;
constexpr double kMaxPathCorrection = 10 * std::numbers::pi / 180;  // rad (the default heading margin)

void AppendJoints(const JointVector& v, std::vector<double>& out) {
  out.insert(out.end(), v.begin(), v.end());
}

// Reads SaveState's numbers in order and checks that there are enough of them.
class StateReader {
 public:
  explicit StateReader(const std::vector<double>& data) : data_(data) {}
  double Next() {
    if (pos_ >= data_.size())
      throw InputError("task state is truncated (" + std::to_string(data_.size()) + " values)");
    return data_[pos_++];
  }
  JointVector Joints() {
    JointVector v;
    for (double& x : v) x = Next();
    return v;
  }
  bool done() const { return pos_ == data_.size(); }

 private:
  const std::vector<double>& data_;
  size_t pos_ = 0;
};

}  // namespace

Go1WalkTask::Go1WalkTask(Robot& robot, const TaskSettings& task, const RewardSettings& reward,
                         double control_dt, uint64_t seed)
    : robot_(robot),
      settings_(task),
      control_dt_(control_dt),
      pipeline_(task.action_range, task.filter_cutoff_hz, control_dt),
      reward_(reward, control_dt),
      noise_rng_(seed, "task.velocity_noise") {
  // The filter and the yaw margin are designed for the period; a robot stepping at another rate breaks both.
  if (std::abs(robot.control_dt() - control_dt) > 1e-9) {
    throw std::invalid_argument("task control_dt " + std::to_string(control_dt) +
                                " s differs from the robot's " + std::to_string(robot.control_dt()) + " s");
  }
}

Eigen::Vector3d Go1WalkTask::ObservedVelocity(const RobotState& state) {
  Eigen::Vector3d noise;
  for (double& n : noise) n = noise_rng_.Normal();
  return state.body_velocity + settings_.velocity_noise_std * noise;
}

std::optional<double> Go1WalkTask::HeadingError(const EulerAngles& angles) const {
  if (!settings_.hold_heading) return std::nullopt;
  return WrapAngle(angles.yaw - TargetYaw());
}

double Go1WalkTask::TargetYaw() const {
  const std::optional<Eigen::Vector2d> position = robot_.ground_position();
  if (settings_.path_lookahead <= 0 || !position || !start_position_) return start_yaw_;
  // Left of the path is positive; the target turns right by the angle to the axis point lookahead ahead,
  // at most kMaxPathCorrection, so that a robot far off its line (early in training, wandering) is asked
  // for nearly the start heading, not to turn and walk back across.
  const Eigen::Vector2d from_start = *position - *start_position_;
  const double left = -std::sin(start_yaw_) * from_start.x() + std::cos(start_yaw_) * from_start.y();
  const double correction = std::atan2(left, settings_.path_lookahead);
  return start_yaw_ - std::clamp(correction, -kMaxPathCorrection, kMaxPathCorrection);
}

Eigen::VectorXf Go1WalkTask::Reset() {
  robot_state_ = robot_.Reset(NominalPose());
  pipeline_.Reset();
  // Fresh values after reset (not the released code's stale previous-episode values, nor its zeros): the
  // robot was just put into the nominal pose, so that is the target it "executed" last.
  previous_target_ = NominalPose();
  const EulerAngles angles = EulerXYZ(robot_state_.orientation);
  reward_.Reset(robot_state_, angles);
  start_yaw_ = angles.yaw;
  start_position_ = robot_.ground_position();
  episode_step_ = 0;
  started_ = true;
  return BuildObservation(robot_state_, angles, ObservedVelocity(robot_state_), previous_target_,
                          HeadingError(angles));
}

StepResult Go1WalkTask::Step(const Eigen::Ref<const Eigen::VectorXf>& action) {
  if (!started_) throw std::logic_error("Go1WalkTask::Step called before Reset");
  const JointCommand command = pipeline_.Apply(action);
  robot_state_ = robot_.Act(command.target);
  ++episode_step_;

  const EulerAngles angles = EulerXYZ(robot_state_.orientation);
  // The reward sees the same noisy velocity as the agent (as the released code does), so the agent can
  // explain its reward from its observation.
  const Eigen::Vector3d observed_velocity = ObservedVelocity(robot_state_);

  StepResult result;
  const std::optional<double> heading_error = HeadingError(angles);
  result.reward_terms = reward_.Compute(robot_state_, angles, observed_velocity, action, heading_error);
  result.reward = result.reward_terms.total();
  result.terminated = IsFall(angles, settings_);
  result.truncated =
      !result.terminated && settings_.max_episode_steps > 0 && episode_step_ >= settings_.max_episode_steps;
  // The action just executed, not the one before it (the released code's one-step lag is not reproduced).
  previous_target_ = command.commanded;
  result.observation =
      BuildObservation(robot_state_, angles, observed_velocity, previous_target_, heading_error);
  // The diagnostics (metrics, evaluation) report the best measurement there is: an outside reference
  // where the robot only estimates its own velocity, so that an estimator run shows how fast it really went.
  const double reference = robot_state_.reference_velocity.x();
  const double forward = std::isnan(reference) ? robot_state_.body_velocity.x() : reference;
  result.diagnostics = {forward, angles.roll, angles.pitch, command.target};
  return result;
}

std::vector<double> Go1WalkTask::SaveState() const {
  std::vector<double> out = {kStateLayoutVersion, started_ ? 1.0 : 0.0, static_cast<double>(episode_step_)};
  const FilterHistory& h = pipeline_.filter().history();
  for (const JointVector* v : {&h.x1, &h.x2, &h.y1, &h.y2, &previous_target_}) AppendJoints(*v, out);
  const RewardMemory& memory = reward_.memory();
  AppendJoints(memory.previous_torque, out);
  out.push_back(memory.previous_yaw);
  // 64-bit words do not fit a double exactly; 32-bit halves do.
  for (uint64_t word : noise_rng_.state()) {
    out.push_back(static_cast<double>(word >> 32));
    out.push_back(static_cast<double>(word & 0xFFFFFFFFull));
  }
  out.push_back(static_cast<double>(memory.yaw_changes.size()));
  out.insert(out.end(), memory.yaw_changes.begin(), memory.yaw_changes.end());
  out.push_back(start_yaw_);
  out.push_back(start_position_ ? 1.0 : 0.0);
  const Eigen::Vector2d start = start_position_.value_or(Eigen::Vector2d::Zero());
  out.insert(out.end(), {start.x(), start.y()});
  return out;
}

void Go1WalkTask::RestoreState(const std::vector<double>& state) {
  StateReader in(state);
  const double layout = in.Next();
  if (layout != 1 && layout != 2 && layout != kStateLayoutVersion) {
    throw InputError("task state has layout version " + std::to_string(layout) + ", expected 1 to " +
                     std::to_string(kStateLayoutVersion));
  }
  const bool started = in.Next() != 0.0;
  const int episode_step = static_cast<int>(in.Next());
  FilterHistory history;
  for (JointVector* v : {&history.x1, &history.x2, &history.y1, &history.y2}) *v = in.Joints();
  const JointVector previous_target = in.Joints();
  RewardMemory memory;
  memory.previous_torque = in.Joints();
  memory.previous_yaw = in.Next();
  Rng::State rng_state;
  for (uint64_t& word : rng_state) {
    const auto high = static_cast<uint64_t>(in.Next());
    word = (high << 32) | static_cast<uint64_t>(in.Next());
  }
  const int num_changes = static_cast<int>(in.Next());
  if (num_changes < 0 || num_changes > reward_.yaw_change_window()) {
    throw InputError("task state holds " + std::to_string(num_changes) + " yaw changes for a window of " +
                     std::to_string(reward_.yaw_change_window()));
  }
  for (int i = 0; i < num_changes; ++i) memory.yaw_changes.push_back(in.Next());
  const double start_yaw = layout >= 2 ? in.Next() : 0.0;
  // Layouts before 3 had no start position: such a run held its start heading (task.path_lookahead 0).
  std::optional<Eigen::Vector2d> start_position;
  if (layout >= 3) {
    const bool measured = in.Next() != 0.0;
    const double x = in.Next();
    const double y = in.Next();
    if (measured) start_position = Eigen::Vector2d(x, y);
  }
  if (!in.done())
    throw InputError("task state has " + std::to_string(state.size()) + " values, more than expected");

  // Only commit once everything was read, so a bad state leaves the task unchanged.
  started_ = started;
  episode_step_ = episode_step;
  pipeline_.filter().set_history(history);
  previous_target_ = previous_target;
  start_yaw_ = start_yaw;
  start_position_ = start_position;
  reward_.set_memory(memory);
  noise_rng_.set_state(rng_state);
}

}  // namespace aprl
