// The driver of the real Go1's low-level link: a 500 Hz loop on its own thread that receives the state,
// interpolates the 20 Hz policy target over the control period, applies the safety layer and sends the
// command. Watchdogs fall back to damping: no valid state for 20 ms, no new target for 200 ms. A joint
// above 60 °C makes the robot sit down slowly and wait for the operator; the remote can pause (hold the
// pose) or stop (damping). Nothing here waits on the policy side.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "aprl/core/percentile.h"
#include "aprl/core/udp_socket.h"
#include "aprl/robot/go1/low_state.h"
#include "aprl/robot/go1/remote_control.h"
#include "aprl/robot/go1/safety_layer.h"
#include "aprl/robot/velocity_estimator.h"

namespace aprl {

struct Go1DriverSettings {
  std::string robot_host = go1::kRobotAddress;
  uint16_t robot_port = go1::kRobotPort;
  uint16_t local_port = go1::kLocalPort;  // 0: any free port
  size_t state_size = go1::kStateSize;    // 820, or the 807-byte form
  double loop_hz = 500;                   // command rate
  int realtime_priority = 80;             // SCHED_FIFO priority of the loop thread (0: normal scheduling)
  double control_dt = 0.05;               // the policy's period: a new target is blended in over it
  Go1SafetySettings safety;
  RemoteSettings remote;
  // run on every valid state (1 kHz); Go1Real sets its process noise per control period
  VelocityEstimatorSettings estimator;
};

enum class DriverMode {
  kWaiting,  // no valid state yet: nothing is commanded
  kActive,   // following the policy's targets
  kHolding,  // the remote's pause: holding the pose of the moment
  kDamping,  // a watchdog, the power limit or the emergency stop: damping until the operator clears it
  kSitting,  // a hot joint: moving to, then holding, the sitting pose until the operator clears it
};
std::string DriverModeName(DriverMode mode);

struct DriverCounters {
  uint64_t sent = 0;
  uint64_t cycles = 0;
  bool realtime = false;     // the loop thread got its SCHED_FIFO priority (needs root or CAP_SYS_NICE)
  PacketCounters received;   // accepted and rejected state packets
  uint64_t dropped = 0;      // state ticks skipped by the robot's millisecond counter (lost packets)
  uint64_t stale = 0;        // states whose tick was not newer than the last accepted one (replayed or
                             // reordered): refused
  uint64_t late_cycles = 0;  // woke more than half a period late
  InterventionCounters interventions;
  double stop_state_age_ms =
      0;                    // age of the newest state when the latest stop began (the watchdog's reaction)
  double peak_power_w = 0;  // highest averaged mechanical power seen
  double jitter_p50_ms = 0, jitter_p99_ms = 0, jitter_max_ms = 0;  // wake-up lateness
  // added delay of the accepted states: each one's age, from the robot's millisecond tick against our clock,
  // over the least delayed state's (a delay present from the first state on cannot be seen this way)
  double delay_p50_ms = 0, delay_p99_ms = 0, delay_max_ms = 0;
};

class Go1Driver {
 public:
  // Opens the socket (throws std::runtime_error naming the port); the loop starts with Start().
  explicit Go1Driver(const Go1DriverSettings& settings);
  ~Go1Driver();

  void Start();
  void Stop();

  // The policy's new joint target (20 Hz); blended in from the previous one over control_dt.
  void SetTarget(const JointVector& target);
  // The newest valid state and how long ago it arrived, s; nullopt before the first.
  std::optional<LowState> LatestState(double* age_s = nullptr) const;
  // The body-frame velocity estimate averaged over the states since the previous call (the latest
  // estimate when none came), m/s.
  Eigen::Vector3d TakeVelocity();
  // Starts the velocity estimate from rest (a new episode, the robot standing).
  void ResetVelocity();
  DriverMode mode() const { return mode_.load(); }
  // Whether the remote asks to pause collection (the trainer skips storing while it does).
  bool paused() const { return mode_.load() == DriverMode::kHolding; }
  // The operator's acknowledgement after a damping or sitting stop: back to following targets, starting
  // from the measured pose.
  void ClearStop();
  // Damping at the trainer's request, between episodes while the operator resets the robot (not a safety
  // intervention); ClearStop ends it.
  void Relax();
  // Brings the robot to rest before the program lets go of it: finishes a sit-down in progress, then damps
  // and keeps damping until every joint has been still for half a second (at most rest_timeout). Returns
  // early, false, when `skip` becomes true or no state arrives; true once the robot is at rest.
  bool ComeToRest(const std::atomic<bool>& skip);
  // What caused the current damping or sitting stop: nullopt while moving or after Relax.
  std::optional<Intervention> stop_reason() const;
  DriverCounters counters() const;
  uint16_t local_port() const { return socket_.local_port(); }

 private:
  double Now() const;  // s since Start, steady clock
  void Loop();
  void Cycle(double now);
  void ReceiveStates(double now);
  JointVector MeasuredPose() const;
  // Whether the newest state shows every joint slower than the rest speed (mutex held).
  bool JointsStill() const;
  // The policy's target blended in from the previous one over control_dt (mutex held).
  JointVector BlendedTarget(double now) const;
  // The joint targets of this cycle in the current mode, or nullopt for damping.
  std::optional<JointVector> CycleTarget(double now);
  void EnterStop(DriverMode mode, Intervention why, double now);
  void RecordJitter(double lateness_s);
  // Whether `tick` is the next state to accept (false: stale, counted); counts the ticks skipped before it
  // and measures its added delay.
  bool AcceptTick(uint32_t tick, double now);

  Go1DriverSettings settings_;
  UdpSocket socket_;
  std::thread thread_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<bool> running_{false};
  std::atomic<DriverMode> mode_{DriverMode::kWaiting};

  mutable std::mutex mutex_;  // guards everything below shared with the policy side
  std::optional<LowState> state_;
  double state_time_ = -1;
  JointVector previous_target_, target_, hold_target_;
  double target_time_ = -1;
  bool clear_requested_ = false;
  std::optional<Intervention> stop_reason_;
  VelocityEstimator estimator_;
  Eigen::Vector3d velocity_sum_ = Eigen::Vector3d::Zero();
  int velocity_count_ = 0;
  DriverCounters counters_;
  RecentValues jitter_ms_;  // recent wake-up latenesses
  RecentValues delay_ms_;   // recent added delays of accepted states

  // loop-thread only
  double stop_time_ = 0;
  double power_w_ = 0;  // Σ|τ·q̇| averaged over power_window
  double last_cycle_ = -1;
  JointVector sit_from_;
  std::optional<uint32_t> last_tick_;
  int64_t unwrapped_tick_ = 0;  // ms: the robot's tick counted past its 32-bit wrap
  double delay_floor_ms_ = 0;   // the least (our clock − tick) seen, rising by the clocks' possible drift
  double delay_s_ = 0;          // of the newest accepted state
};

// The RobotState of a low state (joint order of go1_constants.h: motors 0..11; calibrated foot forces);
// the body velocity is left at zero.
RobotState ToRobotState(const LowState& state);

}  // namespace aprl
