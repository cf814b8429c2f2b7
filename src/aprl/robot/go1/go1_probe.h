// First contact with a Go1 that has just been unpacked: listens to its low-level state for a few seconds
// while sending only idle commands (no torque, no gain), checks every packet against both state layouts,
// the tick rate and the readings, and ends with a verdict. Nothing here can move the robot.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aprl/robot/go1/low_state.h"
#include "aprl/robot/go1/packet_check.h"
#include "aprl/robot/go1/wire_format.h"

namespace aprl {

struct ProbeSettings {
  std::string robot_host = go1::kRobotAddress;
  uint16_t robot_port = go1::kRobotPort;
  uint16_t local_port = go1::kLocalPort;  // 0: any free port
  double seconds = 5.0;                   // how long to listen
  double command_hz = 500;                // rate of the idle commands that make the robot answer
};

struct ProbeReport {
  double seconds = 0;               // listened
  uint64_t packets = 0;             // datagrams received
  PacketCounters full, short_form;  // each packet checked as an 820- and as an 807-byte state
  std::optional<size_t> layout;     // the state size that matched (820 or 807), if any did
  double tick_rate_hz = 0;          // robot ticks per second of our clock over the valid states
  uint64_t tick_gaps = 0;           // ticks skipped between valid states
  uint64_t stale = 0;               // valid states whose tick was not newer than the one before
  std::optional<LowState> last;     // the newest valid state
  // m/s², the mean over the valid states: gravity for a robot that starts and ends the listen at rest, even
  // if it moved (a single reading of a robot settling onto the floor can be far from it)
  std::array<double, 3> mean_accelerometer{};
  std::vector<std::string> problems;  // what looked wrong, one sentence each; empty: all good

  bool ok() const { return layout.has_value() && problems.empty(); }
  // The report for the owner: layout, rate, IMU, joints against the nominal pose, foot forces against
  // the calibration, temperatures, then the verdict.
  std::string Text() const;
};

// Listens for `settings.seconds`; throws std::runtime_error naming the port when it cannot bind.
ProbeReport ProbeGo1(const ProbeSettings& settings);

}  // namespace aprl
