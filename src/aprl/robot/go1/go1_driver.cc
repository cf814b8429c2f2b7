#include "aprl/robot/go1/go1_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "aprl/core/percentile.h"
#include "aprl/core/realtime_priority.h"
#include "aprl/robot/go1/foot_force.h"

namespace aprl {
namespace {

constexpr size_t kJitterWindow = 20000;  // cycles kept for the percentiles (40 s at 500 Hz)
constexpr size_t kDelayWindow = 40000;   // states kept for the percentiles (40 s at 1 kHz)
// Two quartz clocks drift apart by well under 100 ppm, so the delay's floor may rise that fast and no faster:
// a delay that builds up within minutes stays visible.
constexpr double kClockDrift = 1e-4;
// Coming to rest: the joints count as still below this speed, for this long.
constexpr double kRestSpeed = 0.05;      // rad/s
constexpr double kRestSeconds = 0.5;     // s
// A backwards tick after this long without an accepted state is a restarted robot, not a replay.
constexpr double kTickRestartSeconds = 1.0;

}  // namespace

std::string DriverModeName(DriverMode mode) {
  switch (mode) {
    case DriverMode::kWaiting:
      return "waiting";
    case DriverMode::kActive:
      return "active";
    case DriverMode::kHolding:
      return "holding";
    case DriverMode::kDamping:
      return "damping";
    case DriverMode::kSitting:
      return "sitting";
  }
  return "?";
}

RobotState ToRobotState(const LowState& s) {
  RobotState r;
  for (int j = 0; j < kNumJoints; ++j) {
    r.joint_position[j] = s.motors[j].q;
    r.joint_velocity[j] = s.motors[j].dq;
    r.joint_torque[j] = s.motors[j].tau_est;
  }
  for (int i = 0; i < 4; ++i) r.orientation[i] = s.imu.quaternion[i];
  for (int i = 0; i < 3; ++i) {
    r.gyro[i] = s.imu.gyroscope[i];
    r.accelerometer[i] = s.imu.accelerometer[i];
  }
  for (int leg = 0; leg < kNumLegs; ++leg) r.foot_force[leg] = FootForceNewtons(leg, s.foot_force[leg]);
  return r;
}

Go1Driver::Go1Driver(const Go1DriverSettings& settings)
    : settings_(settings),
      socket_(settings.local_port),
      estimator_(settings.estimator),
      jitter_ms_(kJitterWindow),
      delay_ms_(kDelayWindow) {
  socket_.SetPeer(settings.robot_host, settings.robot_port);
  previous_target_ = target_ = hold_target_ = sit_from_ = NominalPose();
}

Go1Driver::~Go1Driver() { Stop(); }

void Go1Driver::Start() {
  if (running_.exchange(true)) return;
  start_ = std::chrono::steady_clock::now();
  thread_ = std::thread([this] { Loop(); });
}

void Go1Driver::Stop() {
  if (!running_.exchange(false)) return;
  thread_.join();
}

double Go1Driver::Now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Go1Driver::Loop() {
  if (settings_.realtime_priority > 0) {
    const bool granted = SetRealtimePriority(settings_.realtime_priority);
    std::lock_guard lock(mutex_);
    counters_.realtime = granted;
  }
  const double period = 1.0 / settings_.loop_hz;
  int64_t k = 0;
  while (running_) {
    const auto scheduled = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(k * period));
    std::this_thread::sleep_until(scheduled);
    const double now = Now();
    const double lateness = now - k * period;
    RecordJitter(lateness);
    Cycle(now);
    // a cycle that overran skips the ticks it missed instead of bursting to catch up
    k = std::max(k + 1, static_cast<int64_t>(now / period) + 1);
  }
}

void Go1Driver::RecordJitter(double lateness_s) {
  std::lock_guard lock(mutex_);
  if (lateness_s > 0.5 / settings_.loop_hz) ++counters_.late_cycles;
  jitter_ms_.Add(1000 * lateness_s);
  counters_.jitter_max_ms = std::max(counters_.jitter_max_ms, 1000 * lateness_s);
}

bool Go1Driver::AcceptTick(uint32_t tick, double now) {
  // the difference as a signed 32-bit number, so the counter's wrap after 49 days is a step of 1
  const int64_t step = last_tick_ ? static_cast<int32_t>(tick - *last_tick_) : 0;
  const bool restart = !last_tick_ || (step <= 0 && now - state_time_ > kTickRestartSeconds);
  if (!restart && step <= 0) {
    ++counters_.stale;
    return false;
  }
  if (!restart && step > 1) counters_.dropped += static_cast<uint64_t>(step - 1);
  unwrapped_tick_ = restart ? tick : unwrapped_tick_ + step;
  const double offset_ms = 1000 * now - static_cast<double>(unwrapped_tick_);
  delay_floor_ms_ =
      restart ? offset_ms : std::min(offset_ms, delay_floor_ms_ + kClockDrift * 1000 * (now - state_time_));
  delay_s_ = (offset_ms - delay_floor_ms_) / 1000;
  delay_ms_.Add(1000 * delay_s_);
  counters_.delay_max_ms = std::max(counters_.delay_max_ms, 1000 * delay_s_);
  last_tick_ = tick;
  return true;
}

void Go1Driver::ReceiveStates(double now) {
  std::array<uint8_t, 2048> buffer;
  while (const std::optional<size_t> n = socket_.Receive(buffer, 0)) {
    PacketError error;
    const size_t size = std::min(*n, buffer.size());
    std::optional<LowState> state =
        *n > buffer.size() ? std::nullopt
                           : DecodeLowState(std::span(buffer).first(size), &error, settings_.state_size);
    counters_.received.Count(*n > buffer.size() ? PacketError::kWrongLength : error);
    if (!state) continue;
    const std::optional<uint32_t> previous_tick = last_tick_;
    if (!AcceptTick(state->tick, now)) continue;
    // the robot's millisecond tick times the estimator's step (1 ms when nothing was lost)
    const uint32_t step = previous_tick ? state->tick - *previous_tick : 1;
    const double dt = 0.001 * (step >= 1 && step < 1000 ? step : 1);
    velocity_sum_ += estimator_.Step(ToRobotState(*state), dt);
    ++velocity_count_;
    const bool first = !state_;
    state_ = std::move(state);
    state_time_ = now;
    if (first) {
      previous_target_ = target_ = MeasuredPose();
      mode_ = DriverMode::kActive;
    }
  }
}

JointVector Go1Driver::MeasuredPose() const {
  JointVector q;
  for (int j = 0; j < kNumJoints; ++j) q[j] = state_->motors[j].q;
  return q;
}

void Go1Driver::EnterStop(DriverMode mode, Intervention why, double now) {
  counters_.interventions.Add(why);
  stop_reason_ = why;
  counters_.stop_state_age_ms = 1000 * (now - state_time_);
  if (mode == DriverMode::kSitting) sit_from_ = MeasuredPose();
  stop_time_ = now;
  mode_ = mode;
}

std::optional<JointVector> Go1Driver::CycleTarget(double now) {
  const Go1SafetySettings& s = settings_.safety;
  const DriverMode mode = mode_.load();
  if (mode == DriverMode::kDamping) return std::nullopt;
  if (mode == DriverMode::kHolding) return hold_target_;
  if (mode == DriverMode::kSitting) {
    const double p = std::clamp((now - stop_time_) / s.sit_seconds, 0.0, 1.0);
    return sit_from_ + p * (SittingPose() - sit_from_);
  }
  return BlendedTarget(now);
}

JointVector Go1Driver::BlendedTarget(double now) const {
  const double p = target_time_ < 0 ? 1.0 : std::clamp((now - target_time_) / settings_.control_dt, 0.0, 1.0);
  return previous_target_ + p * (target_ - previous_target_);
}

void Go1Driver::Cycle(double now) {
  std::lock_guard lock(mutex_);
  ++counters_.cycles;
  ReceiveStates(now);
  if (!state_) {  // the handshake: idle commands until the robot answers
    counters_.sent += socket_.Send(EncodeLowCommand(LowCommand{})) ? 1 : 0;
    return;
  }
  const Go1SafetySettings& s = settings_.safety;
  const DriverMode mode = mode_.load();
  const bool moving = mode == DriverMode::kActive || mode == DriverMode::kHolding;
  const RemoteState remote = DecodeRemote(state_->wireless);
  JointVector dq, torque;
  double hottest = -1e9;
  for (int j = 0; j < kNumJoints; ++j) {
    dq[j] = state_->motors[j].dq;
    torque[j] = state_->motors[j].tau_est;
    hottest = std::max<double>(hottest, state_->motors[j].temperature);
  }
  // a burst of power at one impact is not a drain the battery needs protecting from: the limit holds the
  // average over power_window
  const double dt = last_cycle_ < 0 ? 0 : now - last_cycle_;
  last_cycle_ = now;
  power_w_ += std::min(1.0, dt / s.power_window) * (MechanicalPower(torque, dq) - power_w_);
  counters_.peak_power_w = std::max(counters_.peak_power_w, power_w_);
  if (clear_requested_ && !moving) {
    previous_target_ = target_ = MeasuredPose();
    target_time_ = -1;
    stop_reason_.reset();
    mode_ = DriverMode::kActive;
  }
  clear_requested_ = false;
  if (moving && now - state_time_ > s.state_timeout) {
    EnterStop(DriverMode::kDamping, Intervention::kStateTimeout, now);
  } else if (moving && delay_s_ > s.max_state_delay) {
    EnterStop(DriverMode::kDamping, Intervention::kStateDelay, now);
  } else if (mode != DriverMode::kDamping && EmergencyStopRequested(remote, settings_.remote)) {
    EnterStop(DriverMode::kDamping, Intervention::kEmergencyStop, now);
  } else if (mode == DriverMode::kActive && target_time_ >= 0 && now - target_time_ > s.target_timeout) {
    EnterStop(DriverMode::kDamping, Intervention::kTargetTimeout, now);
  } else if (moving && power_w_ > s.max_power) {
    EnterStop(DriverMode::kDamping, Intervention::kPowerLimit, now);
  } else if (moving && hottest > s.max_temperature) {
    EnterStop(DriverMode::kSitting, Intervention::kTemperature, now);
  } else if (mode == DriverMode::kActive && PauseRequested(remote, settings_.remote)) {
    hold_target_ = MeasuredPose();
    mode_ = DriverMode::kHolding;
  } else if (mode == DriverMode::kHolding && !PauseRequested(remote, settings_.remote)) {
    previous_target_ = target_ = hold_target_;
    target_time_ = now;
    mode_ = DriverMode::kActive;
  }
  std::optional<JointVector> target = CycleTarget(now);
  LowCommand command = DampingCommand(s);
  if (target) {
    counters_.interventions.Add(Intervention::kTorqueCutoff, CutOffTorque(s, MeasuredPose(), dq, *target));
    counters_.interventions.Add(Intervention::kJointLimit, ClampToJointLimits(*target));
    command = ServoCommand(s, *target);
  }
  counters_.sent += socket_.Send(EncodeLowCommand(command)) ? 1 : 0;
}

void Go1Driver::SetTarget(const JointVector& target) {
  std::lock_guard lock(mutex_);
  const double now = Now();
  previous_target_ = BlendedTarget(now);  // the new blend starts from where the current one is
  target_ = target;
  target_time_ = now;
}

std::optional<LowState> Go1Driver::LatestState(double* age_s) const {
  std::lock_guard lock(mutex_);
  if (age_s != nullptr) *age_s = state_ ? Now() - state_time_ : 0;
  return state_;
}

Eigen::Vector3d Go1Driver::TakeVelocity() {
  std::lock_guard lock(mutex_);
  const Eigen::Vector3d v =
      velocity_count_ > 0 ? Eigen::Vector3d(velocity_sum_ / velocity_count_) : estimator_.velocity();
  velocity_sum_.setZero();
  velocity_count_ = 0;
  return v;
}

void Go1Driver::ResetVelocity() {
  std::lock_guard lock(mutex_);
  estimator_.Reset();
  velocity_sum_.setZero();
  velocity_count_ = 0;
}

void Go1Driver::ClearStop() {
  std::lock_guard lock(mutex_);
  clear_requested_ = true;
}

void Go1Driver::Relax() {
  std::lock_guard lock(mutex_);
  const DriverMode mode = mode_.load();
  if (mode != DriverMode::kActive && mode != DriverMode::kHolding) return;  // a stop stays what it is
  stop_reason_.reset();
  mode_ = DriverMode::kDamping;
}

bool Go1Driver::JointsStill() const {
  if (!state_) return false;
  for (int j = 0; j < kNumJoints; ++j)
    if (std::abs(state_->motors[j].dq) > kRestSpeed) return false;
  return true;
}

bool Go1Driver::ComeToRest(const std::atomic<bool>& skip) {
  auto wait = [this, &skip](const std::function<bool()>& done, double timeout) {
    const double give_up = Now() + timeout;
    while (!skip.load() && Now() < give_up) {
      {
        std::lock_guard lock(mutex_);
        if (done()) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
  };
  const double sit = settings_.safety.sit_seconds;
  // a sit-down in progress ends in the sitting pose first: damping half-way would drop the robot
  wait([this, sit] { return mode_.load() != DriverMode::kSitting || Now() - stop_time_ >= sit; }, sit + 0.1);
  if (skip.load()) return false;
  {
    std::lock_guard lock(mutex_);
    if (mode_.load() != DriverMode::kWaiting) mode_ = DriverMode::kDamping;  // the stop's reason is kept
  }
  double still_since = -1;
  bool silent = false;
  const bool settled = wait(
      [this, &still_since, &silent] {
        const double now = Now();
        silent = now - state_time_ > kTickRestartSeconds;  // a robot that stopped answering
        if (silent) return true;
        if (!JointsStill()) {
          still_since = -1;
          return false;
        }
        if (still_since < 0) still_since = now;
        return now - still_since >= kRestSeconds;
      },
      settings_.safety.rest_timeout);
  return settled && !silent;
}

std::optional<Intervention> Go1Driver::stop_reason() const {
  std::lock_guard lock(mutex_);
  return stop_reason_;
}

DriverCounters Go1Driver::counters() const {
  std::lock_guard lock(mutex_);
  DriverCounters c = counters_;
  c.jitter_p50_ms = Percentile(jitter_ms_.values(), 0.5);
  c.jitter_p99_ms = Percentile(jitter_ms_.values(), 0.99);
  c.delay_p50_ms = Percentile(delay_ms_.values(), 0.5);
  c.delay_p99_ms = Percentile(delay_ms_.values(), 0.99);
  return c;
}

}  // namespace aprl
