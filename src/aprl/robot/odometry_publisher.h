// The sending end of the odometry stream (odometry_message.h) for the emulator: the simulator's true trunk
// velocity and pose at a tracker's rate, with a tracker's faults (noise, latency, loss), to a UDP port on
// which `aprl robot` listens (real.odometry_port).
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "aprl/core/random.h"
#include "aprl/core/udp_socket.h"
#include "aprl/robot/odometry_message.h"

namespace aprl {

struct OdometryStreamSettings {
  std::string host = "127.0.0.1";
  uint16_t port = 0;  // where the samples go (0: no stream)
  double hz = 100;    // samples per second
  double noise = 0;   // m/s: σ of Gaussian noise on each velocity axis (and σ / hz m on each position axis)
  double latency = 0;  // s each sample waits before it leaves
  double loss = 0;     // share of samples not sent, [0, 1]
  uint64_t seed = 2;   // of the noise and loss draws
};

struct OdometryStreamCounters {
  uint64_t sent = 0;
  uint64_t lost = 0;  // dropped by `loss`
};

class OdometryPublisher {
 public:
  // Opens a socket towards host:port (throws std::runtime_error naming the host).
  explicit OdometryPublisher(const OdometryStreamSettings& settings);

  // Called at every simulator tick with the truth at time `now` (s); publishes at the stream's rate.
  void Tick(double now, const Eigen::Vector3d& trunk_velocity, const Eigen::Vector3d& position,
            const Eigen::Vector4d& orientation);
  const OdometryStreamCounters& counters() const { return counters_; }

 private:
  OdometryStreamSettings settings_;
  UdpSocket socket_;
  Rng rng_;
  double next_time_ = 0;
  uint32_t sequence_ = 0;
  std::deque<std::pair<double, std::vector<uint8_t>>> outbox_;  // samples waiting out the latency
  OdometryStreamCounters counters_;
};

}  // namespace aprl
