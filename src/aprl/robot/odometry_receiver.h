// The receiving end of the odometry stream (odometry_message.h): a thread that keeps the newest sample
// and when it arrived, and the trunk-frame velocity for each control step, from the stream's velocity or
// by differentiating its pose (as the released code treated its RealSense T265). A sample that is not
// newer than the last one is refused as stale; a control step whose newest sample is older than the
// timeout gets no velocity at all, so that nothing stale is ever used.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>

#include "aprl/core/percentile.h"
#include "aprl/core/udp_socket.h"
#include "aprl/robot/odometry_message.h"

namespace aprl {

struct OdometrySettings {
  uint16_t port = 0;       // UDP port the stream arrives on (0: a free one)
  double timeout = 0.1;    // s: a newest sample older than this at a control step means no velocity
  bool from_pose = false;  // differentiate the pose even when the stream also carries a velocity
  double max_speed = 1.5;  // m/s per axis: the pose difference is clipped to it (the released T265 code)
  // s without an accepted sample after which an older time is taken for a restarted sender
  double restart_after = 1.0;
};

struct OdometryCounters {
  uint64_t received = 0;  // samples accepted
  uint64_t refused = 0;   // datagrams that were not a valid sample (length, magic, fields, not finite)
  uint64_t stale = 0;     // samples whose time was not newer than the last accepted one: refused
  uint64_t taken = 0;     // control steps that asked for a velocity
  uint64_t missing = 0;   // of those, steps that got none: no sample within the timeout
  double age_p50_ms = 0, age_p99_ms = 0, age_max_ms = 0;  // the newest sample's age at each control step
};

class OdometryReceiver {
 public:
  // Binds the port (throws std::runtime_error naming it); the thread starts with Start().
  explicit OdometryReceiver(const OdometrySettings& settings);
  ~OdometryReceiver();

  void Start();
  void Stop();
  // The trunk-frame velocity for the control step now, m/s: the mean of the velocities received since the
  // previous call (the newest when none came), or the pose's displacement since the previous call over
  // the senders' time between them; nullopt, counted as missing, when the newest sample is older than the
  // timeout.
  std::optional<Eigen::Vector3d> TakeVelocity();
  // A new episode: the velocity restarts from rest and the pose difference from the newest pose.
  void Reset();
  // Whether any sample has arrived, and how long ago the newest did, s.
  bool heard(double* age_s = nullptr) const;
  OdometryCounters counters() const;
  uint16_t port() const { return socket_.local_port(); }

 private:
  double Now() const;
  void Loop();
  void Accept(const OdometrySample& sample, double now);
  Eigen::Vector3d PoseVelocity();  // mutex held

  OdometrySettings settings_;
  UdpSocket socket_;
  std::chrono::steady_clock::time_point start_;
  std::thread thread_;
  std::atomic<bool> running_{false};

  mutable std::mutex mutex_;
  std::optional<OdometrySample> newest_;
  double newest_arrival_ = -1;
  std::optional<OdometrySample> reference_pose_;  // the pose at the previous control step
  Eigen::Vector3d velocity_sum_ = Eigen::Vector3d::Zero();
  int velocity_count_ = 0;
  Eigen::Vector3d held_ = Eigen::Vector3d::Zero();  // the previous step's velocity
  OdometryCounters counters_;
  RecentValues age_ms_{4096};
};

}  // namespace aprl
