#include "aprl/robot/go1/go1_emulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "aprl/core/realtime_priority.h"
#include "aprl/robot/go1/foot_force.h"

namespace aprl {
namespace {

SimSettings AtStateRate(SimSettings sim, double state_hz) {
  sim.physics_dt = 1.0 / state_hz;
  sim.push_force_fraction = 0;  // the real world pushes nobody
  return sim;
}

// The IMU's own rpy field: the yaw-pitch-roll (ZYX) angles, not the task's XYZ decomposition (spec §7.4
// lists the difference), so the emulator sends what the real board sends.
std::array<float, 3> RollPitchYaw(const Eigen::Vector4d& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {static_cast<float>(std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))),
          static_cast<float>(std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0))),
          static_cast<float>(std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))};
}

}  // namespace

Go1Emulator::Go1Emulator(const EmulatorSettings& settings)
    : settings_(settings),
      socket_(settings.port),
      robot_(AtStateRate(settings.sim, settings.state_hz), RobotSettings{}, 1),
      fault_rng_(settings.faults.seed, "emulator_faults") {
  if (settings.odometry.port != 0) odometry_.emplace(settings.odometry);
  reading_ = robot_.Reset(NominalPose());
}

Go1Emulator::~Go1Emulator() { Stop(); }

void Go1Emulator::Start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { Loop(); });
}

void Go1Emulator::Stop() {
  if (!running_.exchange(false)) return;
  thread_.join();
}

void Go1Emulator::Loop() {
  if (settings_.realtime_priority > 0) {
    const bool granted = SetRealtimePriority(settings_.realtime_priority);
    std::lock_guard lock(mutex_);
    counters_.realtime = granted;
  }
  const auto start = std::chrono::steady_clock::now();
  const double period = 1.0 / settings_.state_hz;
  for (int64_t k = 0; running_; ++k) {
    std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                              std::chrono::duration<double>(k * period)));
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (now - k * period > period) {
      std::lock_guard lock(mutex_);
      ++counters_.late_ticks;
    }
    Tick(now);
  }
}

JointVector Go1Emulator::MotorTorque(const RobotState& reading) const {
  JointVector torque = JointVector::Zero();
  if (!command_) return torque;
  for (int j = 0; j < kNumJoints; ++j) {
    const MotorCommand& c = command_->motors[j];
    if (c.mode != go1::kModeServo) continue;
    double tau = c.tau;
    if (c.q != go1::kPosStop) tau += c.kp * (c.q - reading.joint_position[j]);
    if (c.dq != go1::kVelStop) tau += c.kd * (c.dq - reading.joint_velocity[j]);
    torque[j] = tau;
  }
  return torque;
}

LowState Go1Emulator::ToLowState(const RobotState& r, double now) const {
  LowState s;
  for (int i = 0; i < 4; ++i) s.imu.quaternion[i] = static_cast<float>(r.orientation[i]);
  for (int i = 0; i < 3; ++i) {
    s.imu.gyroscope[i] = static_cast<float>(r.gyro[i]);
    s.imu.accelerometer[i] = static_cast<float>(r.accelerometer[i]);
  }
  s.imu.rpy = RollPitchYaw(r.orientation);
  s.imu.temperature = 40;
  const EmulatorFaults& f = settings_.faults;
  for (int j = 0; j < kNumJoints; ++j) {
    MotorState& m = s.motors[j];
    m.mode = go1::kModeServo;
    m.q = static_cast<float>(r.joint_position[j]);
    m.dq = static_cast<float>(r.joint_velocity[j]);
    m.tau_est = static_cast<float>(r.joint_torque[j]);
    const bool hot = j == f.hot_joint && now >= f.hot_from;
    m.temperature = static_cast<int8_t>(hot ? f.hot_temperature : settings_.joint_temperature);
  }
  for (int leg = 0; leg < kNumLegs; ++leg) s.foot_force[leg] = FootForceRaw(leg, r.foot_force[leg]);
  s.tick = tick_;
  s.wireless = EncodeRemote(remote_);
  return s;
}

void Go1Emulator::SendState(std::vector<uint8_t> packet, double now) {
  const EmulatorFaults& f = settings_.faults;
  const bool silent = f.silent_from >= 0 && now >= f.silent_from && now < f.silent_from + f.silent_seconds;
  if (silent || fault_rng_.Uniform() < f.packet_loss) {
    ++counters_.states_lost;
    return;
  }
  if (fault_rng_.Uniform() < f.corrupt) {
    packet[100] ^= 0x5A;
    ++counters_.states_corrupted;
  }
  outbox_.emplace_back(now + (now >= f.latency_from ? f.extra_latency : 0.0), std::move(packet));
}

void Go1Emulator::Tick(double now) {
  std::lock_guard lock(mutex_);
  std::array<uint8_t, 2048> buffer;
  while (const std::optional<size_t> n = socket_.Receive(buffer, 0)) {
    PacketError error = PacketError::kWrongLength;
    std::optional<LowCommand> command;
    if (*n <= buffer.size()) command = DecodeLowCommand(std::span(buffer).first(*n), &error);
    counters_.commands.Count(error);
    if (!command) continue;
    command_ = std::move(command);
    socket_.ReplyToLastSender();
  }
  reading_ = robot_.StepTorque(MotorTorque(reading_));
  counters_.forward_distance += reading_.body_velocity.x() / settings_.state_hz;
  if (settings_.auto_reset) ResetIfFallen(now);
  if (odometry_) odometry_->Tick(now, reading_.body_velocity, robot_.trunk_position(), reading_.orientation);
  ++tick_;
  ++counters_.steps;
  if (socket_.has_peer()) SendState(EncodeLowState(ToLowState(reading_, now), settings_.state_size), now);
  while (!outbox_.empty() && outbox_.front().first <= now) {
    counters_.states_sent += socket_.Send(outbox_.front().second) ? 1 : 0;
    outbox_.pop_front();
  }
}

bool Go1Emulator::Limp() const {
  bool limp = command_.has_value();
  for (int j = 0; limp && j < kNumJoints; ++j) limp = command_->motors[j].kp == 0;
  return limp;
}

bool Go1Emulator::Damped() const {
  std::lock_guard lock(mutex_);
  return !command_ || Limp();
}

void Go1Emulator::ResetIfFallen(double now) {
  const std::array<float, 3> rpy = RollPitchYaw(reading_.orientation);
  const double limit = settings_.fallen_tilt * std::numbers::pi / 180;
  const bool lying = robot_.trunk_position().z() < settings_.fallen_height;
  // the controller let go (no position gain on any leg motor: damping): the operator picks the robot up
  const bool limp = Limp();
  if (std::abs(rpy[0]) < limit && std::abs(rpy[1]) < limit && !lying && !limp) {
    fallen_since_ = -1;
    return;
  }
  if (fallen_since_ < 0) fallen_since_ = now;
  if (now - fallen_since_ < settings_.reset_after) return;
  reading_ = robot_.Reset(NominalPose());
  fallen_since_ = -1;
  ++counters_.auto_resets;
}

void Go1Emulator::ResetRobot() {
  std::lock_guard lock(mutex_);
  reading_ = robot_.Reset(NominalPose());
}

void Go1Emulator::SetRemote(const RemoteState& remote) {
  std::lock_guard lock(mutex_);
  remote_ = remote;
}

RobotState Go1Emulator::TrueState() const {
  std::lock_guard lock(mutex_);
  return reading_;
}

double Go1Emulator::TrunkHeight() const {
  std::lock_guard lock(mutex_);
  return robot_.trunk_position().z();
}

EmulatorCounters Go1Emulator::counters() const {
  std::lock_guard lock(mutex_);
  EmulatorCounters c = counters_;
  if (odometry_) c.odometry = odometry_->counters();
  return c;
}

}  // namespace aprl
