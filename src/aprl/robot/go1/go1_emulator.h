// A simulated Go1 that speaks the robot's side of the low-level link on a UDP port: the MuJoCo Go1 of
// part 1 steps at 1 kHz in real time, runs the motor board's PD from the gains each command carries, and
// sends a state packet every millisecond to whoever commanded it. Faults can be injected: state packet
// loss, extra latency, corrupted CRCs, a silent period, and a hot joint.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "aprl/core/random.h"
#include "aprl/core/udp_socket.h"
#include "aprl/robot/go1/low_command.h"
#include "aprl/robot/go1/low_state.h"
#include "aprl/robot/go1/remote_control.h"
#include "aprl/robot/mujoco_go1.h"
#include "aprl/robot/odometry_publisher.h"

namespace aprl {

struct EmulatorFaults {
  double packet_loss = 0;       // share of state packets not sent, [0, 1]
  double extra_latency = 0;     // s added before each state packet leaves
  double latency_from = 0;      // s after start from when extra_latency applies
  double corrupt = 0;           // share of state packets sent with a wrong CRC, [0, 1]
  double silent_from = -1;      // s after start when the robot stops sending (< 0: never)
  double silent_seconds = 0;    // how long it stays silent
  int hot_joint = -1;           // joint whose temperature rises (-1: none)
  double hot_from = 0;          // s after start when it is hot
  double hot_temperature = 70;  // °C it reports then
  uint64_t seed = 1;            // of the loss and corruption draws
};

struct EmulatorSettings {
  uint16_t port = go1::kRobotPort;  // 0: a free port
  size_t state_size = go1::kStateSize;
  SimSettings sim;  // physics_dt is set to the state period
  double state_hz = 1000;
  // SCHED_FIFO priority of the 1 kHz loop (0: normal scheduling): like the driver's, so the learner's load
  // does not stall the robot's side of the link
  int realtime_priority = 80;
  double joint_temperature = 35;  // °C reported normally
  EmulatorFaults faults;
  // stand the robot up by itself (as an operator would) after it has lain fallen or limp for reset_after:
  // tipped beyond fallen_tilt (a robot that sat down after a fall counts too), the trunk below
  // fallen_height (it stands at about 0.3 m), or commanded to damping (the controller let go of it)
  bool auto_reset = false;
  double reset_after = 1.0;     // s
  double fallen_height = 0.18;  // m
  double fallen_tilt = 35.0;    // °, roll or pitch (the walking task ends episodes at 30°)
  // the true trunk velocity and pose as a tracker would publish them (odometry.port 0: none)
  OdometryStreamSettings odometry;
};

struct EmulatorCounters {
  uint64_t states_sent = 0;
  uint64_t states_lost = 0;  // dropped by packet_loss (and the silent period)
  uint64_t states_corrupted = 0;
  PacketCounters commands;  // command packets accepted and refused
  uint64_t steps = 0;
  uint64_t auto_resets = 0;
  uint64_t late_ticks = 0;  // the loop woke more than a state period late (its states then left in a burst)
  bool realtime = false;    // the loop got its SCHED_FIFO priority
  double forward_distance = 0;  // m: ∫ true body-frame x velocity dt, the ground truth of the trainer's
                                // velocity estimate
  OdometryStreamCounters odometry;  // samples of the odometry stream sent and lost
};

class Go1Emulator {
 public:
  // Loads the scene and binds the port (throws naming the port or the scene).
  explicit Go1Emulator(const EmulatorSettings& settings);
  ~Go1Emulator();

  void Start();
  void Stop();
  // Stands the robot up again in the nominal pose (the operator's reset, or --auto-reset).
  void ResetRobot();
  // What the wireless remote sends from now on (the operator's sticks and buttons).
  void SetRemote(const RemoteState& remote);
  // The simulator's true reading (ground truth for the velocity estimator).
  RobotState TrueState() const;
  // Trunk height above the start, m (to see falls).
  // Whether the latest command has no position gain on any leg motor (damping, or nothing commanded yet).
  bool Damped() const;
  double TrunkHeight() const;
  EmulatorCounters counters() const;
  uint16_t port() const { return socket_.local_port(); }

 private:
  void Loop();
  void Tick(double now);
  JointVector MotorTorque(const RobotState& reading) const;
  LowState ToLowState(const RobotState& reading, double now) const;
  void SendState(std::vector<uint8_t> packet, double now);
  // --auto-reset: stands the robot up once it has lain fallen for reset_after.
  void ResetIfFallen(double now);
  bool Limp() const;  // the latest command has no position gain on any leg motor (mutex held)

  EmulatorSettings settings_;
  UdpSocket socket_;
  mutable std::mutex mutex_;
  MujocoGo1 robot_;
  RobotState reading_;
  std::optional<LowCommand> command_;
  RemoteState remote_;
  Rng fault_rng_;
  std::optional<OdometryPublisher> odometry_;
  EmulatorCounters counters_;
  std::deque<std::pair<double, std::vector<uint8_t>>> outbox_;  // packets waiting out the extra latency
  uint32_t tick_ = 0;
  double fallen_since_ = -1;  // s, while the trunk is tipped over
  std::thread thread_;
  std::atomic<bool> running_{false};
};

}  // namespace aprl
