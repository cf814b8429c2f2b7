#include "aprl/robot/go1/go1_probe.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "aprl/core/udp_socket.h"
#include "aprl/robot/go1/foot_force.h"
#include "aprl/robot/go1/low_command.h"
#include "aprl/robot/go1_constants.h"

namespace aprl {
namespace {

using Clock = std::chrono::steady_clock;

// What a healthy robot shows; beyond these the probe says what looks wrong.
constexpr double kTickRateTolerance = 0.05;  // share off the 1 kHz state rate
constexpr double kMaxTemperature = 60.0;     // °C, the driver's sit-down threshold
constexpr double kGravity = 9.81;            // m/s²
constexpr double kGravityTolerance = 1.5;    // m/s² off |g| for a robot at rest
constexpr double kStateRateHz = 1000;

std::string Format(const char* format, auto... values) {
  char text[256];
  std::snprintf(text, sizeof(text), format, values...);
  return text;
}

// The readings that a robot at rest must show; each problem in one sentence.
void CheckReadings(const LowState& s, const std::array<double, 3>& a, std::vector<std::string>& problems) {
  const double g = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  if (std::abs(g - kGravity) > kGravityTolerance)
    problems.push_back(Format("the accelerometer reads %.2f m/s², not gravity (9.81): is the IMU alive?", g));
  const auto& q = s.imu.quaternion;
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1) > 0.01) problems.push_back(Format("the IMU quaternion has norm %.3f, not 1", norm));
  const JointVector lower = JointLowerLimits(), upper = JointUpperLimits();
  for (int j = 0; j < kNumJoints; ++j) {
    const MotorState& m = s.motors[j];
    const std::string name = std::string(kLegNames[j / 3]) + " " + std::string(kJointTypeNames[j % 3]);
    if (m.q < lower[j] - 0.1 || m.q > upper[j] + 0.1) {
      problems.push_back(
          Format("%s reads %.3f rad, outside its range [%.3f, %.3f]: check the joint order and "
                 "the motor's encoder",
                 name.c_str(), m.q, lower[j], upper[j]));
    }
    if (m.temperature > kMaxTemperature)
      problems.push_back(
          Format("%s is at %d °C, above %.0f °C: let it cool", name.c_str(), m.temperature, kMaxTemperature));
  }
}

}  // namespace

ProbeReport ProbeGo1(const ProbeSettings& settings) {
  UdpSocket socket(settings.local_port);
  socket.SetPeer(settings.robot_host, settings.robot_port);
  // every motor idle: mode 0, no gain, no torque; the robot answers commands, so it must get some
  const CommandPacket idle = EncodeLowCommand(LowCommand{});
  ProbeReport r;
  std::optional<uint32_t> first_tick, last_tick;
  double first_time = 0, last_time = 0;
  const auto start = Clock::now();
  const auto period = std::chrono::duration<double>(1.0 / settings.command_hz);
  std::array<uint8_t, 2048> buffer;
  for (int64_t k = 0;; ++k) {
    const double now = std::chrono::duration<double>(Clock::now() - start).count();
    if (now >= settings.seconds) break;
    socket.Send(idle);
    while (const std::optional<size_t> n = socket.Receive(buffer, 0)) {
      ++r.packets;
      const std::span<const uint8_t> packet = std::span(buffer).first(std::min(*n, buffer.size()));
      PacketError full_error, short_error;
      std::optional<LowState> full = DecodeLowState(packet, &full_error, go1::kStateSize);
      std::optional<LowState> brief = DecodeLowState(packet, &short_error, go1::kStateSizeShort);
      r.full.Count(*n > buffer.size() ? PacketError::kWrongLength : full_error);
      r.short_form.Count(*n > buffer.size() ? PacketError::kWrongLength : short_error);
      std::optional<LowState>& state = full ? full : brief;
      if (!state) continue;
      if (last_tick && static_cast<int32_t>(state->tick - *last_tick) <= 0) {
        ++r.stale;
        continue;
      }
      if (last_tick) r.tick_gaps += state->tick - *last_tick - 1;
      if (!first_tick) {
        first_tick = state->tick;
        first_time = now;
      }
      last_tick = state->tick;
      last_time = now;
      for (int i = 0; i < 3; ++i) r.mean_accelerometer[i] += state->imu.accelerometer[i];
      r.last = std::move(state);
    }
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(period * (k + 1)));
  }
  r.seconds = settings.seconds;
  const uint64_t valid = r.full.accepted + r.short_form.accepted - r.stale;
  for (double& a : r.mean_accelerometer) a /= static_cast<double>(std::max<uint64_t>(1, valid));
  if (r.full.accepted > 0 || r.short_form.accepted > 0)
    r.layout = r.full.accepted >= r.short_form.accepted ? go1::kStateSize : go1::kStateSizeShort;
  if (last_time > first_time) r.tick_rate_hz = (*last_tick - *first_tick) / (last_time - first_time);

  auto& problems = r.problems;
  if (r.packets == 0) {
    problems.push_back(
        Format("nothing arrived from %s:%u in %.1f s: is the robot on, in low-level mode, and "
               "this computer on its network (192.168.123.x)?",
               settings.robot_host.c_str(), settings.robot_port, settings.seconds));
    return r;
  }
  if (!r.layout) {
    problems.push_back(
        Format("none of the %llu packets is a valid state of either layout (820: %llu bad CRC, "
               "%llu bad header, %llu wrong length; 807: %llu, %llu, %llu)",
               static_cast<unsigned long long>(r.packets), static_cast<unsigned long long>(r.full.bad_crc),
               static_cast<unsigned long long>(r.full.bad_header),
               static_cast<unsigned long long>(r.full.wrong_length),
               static_cast<unsigned long long>(r.short_form.bad_crc),
               static_cast<unsigned long long>(r.short_form.bad_header),
               static_cast<unsigned long long>(r.short_form.wrong_length)));
    return r;
  }
  const PacketCounters& used = *r.layout == go1::kStateSize ? r.full : r.short_form;
  const uint64_t refused = r.packets - used.accepted;
  if (refused > 0) {
    problems.push_back(
        Format("%llu of %llu packets failed the %zu-byte layout's checks (%llu bad CRC): the "
               "link corrupts packets",
               static_cast<unsigned long long>(refused), static_cast<unsigned long long>(r.packets),
               *r.layout, static_cast<unsigned long long>(used.bad_crc)));
  }
  if (r.tick_rate_hz > 0 && std::abs(r.tick_rate_hz / kStateRateHz - 1) > kTickRateTolerance)
    problems.push_back(Format("the robot's tick advances %.0f times a second, not 1000", r.tick_rate_hz));
  const double expected = static_cast<double>(used.accepted + r.tick_gaps);
  if (expected > 0 && r.tick_gaps / expected > 0.01)
    problems.push_back(Format("%.1f %% of the states were lost on the way", 100 * r.tick_gaps / expected));
  if (r.stale > 0)
    problems.push_back(Format("%llu states came with an old tick (replayed or reordered)",
                              static_cast<unsigned long long>(r.stale)));
  if (r.last) CheckReadings(*r.last, r.mean_accelerometer, problems);
  return r;
}

std::string ProbeReport::Text() const {
  std::string t = Format(
      "listened %.1f s: %llu packets; as 820-byte states %llu valid, as 807-byte %llu valid\n", seconds,
      static_cast<unsigned long long>(packets), static_cast<unsigned long long>(full.accepted),
      static_cast<unsigned long long>(short_form.accepted));
  if (last) {
    const LowState& s = *last;
    t += Format("tick rate %.0f /s, %llu ticks lost, %llu stale\n", tick_rate_hz,
                static_cast<unsigned long long>(tick_gaps), static_cast<unsigned long long>(stale));
    t += Format(
        "IMU: rpy %.3f %.3f %.3f rad, gyro %.3f %.3f %.3f rad/s, accelerometer %.2f %.2f %.2f m/s², %d °C\n",
        s.imu.rpy[0], s.imu.rpy[1], s.imu.rpy[2], s.imu.gyroscope[0], s.imu.gyroscope[1], s.imu.gyroscope[2],
        s.imu.accelerometer[0], s.imu.accelerometer[1], s.imu.accelerometer[2], s.imu.temperature);
    const JointVector nominal = NominalPose();
    t += "joint        q (rad)  nominal  difference  temperature\n";
    for (int j = 0; j < kNumJoints; ++j) {
      const std::string name = std::string(kLegNames[j / 3]) + " " + std::string(kJointTypeNames[j % 3]);
      t += Format("%-10s %9.3f %8.3f %11.3f %9d °C\n", name.c_str(), s.motors[j].q, nominal[j],
                  s.motors[j].q - nominal[j], s.motors[j].temperature);
    }
    t += "foot   raw  in the air (n)  standing (h)  force (N)\n";
    for (int leg = 0; leg < kNumLegs; ++leg) {
      t += Format("%-4s %5d %14.0f %13.0f %10.1f\n", std::string(kLegNames[leg]).c_str(), s.foot_force[leg],
                  go1::kFootForceNoContact[leg], go1::kFootForceContact[leg],
                  FootForceNewtons(leg, s.foot_force[leg]));
    }
  }
  if (ok()) {
    t += Format("verdict: OK, the %zu-byte state layout (set real.state_size = %zu)\n", *layout, *layout);
  } else {
    t += layout ? Format("verdict: the %zu-byte state layout matched, but:\n", *layout)
                : std::string("verdict: no valid state:\n");
    for (const std::string& p : problems) t += "  - " + p + "\n";
  }
  return t;
}

}  // namespace aprl
