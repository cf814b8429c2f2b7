// The real Go1 (or its emulator) behind the Robot interface: the driver's 500 Hz link underneath (and its
// velocity estimate from every state), and a steady 20 Hz schedule: Act sends the target at once and
// returns the reading at the next control deadline, counting the deadlines it missed.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "aprl/robot/go1/go1_driver.h"
#include "aprl/robot/robot.h"

namespace aprl {

struct Go1RealSettings {
  Go1DriverSettings driver;          // its estimator gives the body velocity
  double stand_seconds = 1.0;        // Reset blends from the measured pose to the requested one over this
  double first_state_timeout = 2.0;  // s Reset waits for the robot's first state
};

struct ControlTiming {
  double jitter_p50_ms = 0, jitter_p99_ms = 0, jitter_max_ms = 0;  // |wake-up − deadline| of Act
  int64_t steps = 0;
  int64_t missed_deadlines = 0;  // Act called after its deadline had passed, or woken a period late
};

class Go1Real : public Robot {
 public:
  // Opens the link and starts the driver's loop (throws std::runtime_error naming the port).
  explicit Go1Real(const Go1RealSettings& settings);

  // Waits up to first_state_timeout for the robot's first state; std::runtime_error naming the host and
  // port when none comes.
  void WaitForState();
  // Waits for the robot's state (WaitForState), then moves to `pose` over stand_seconds; a fresh velocity
  // estimate.
  RobotState Reset(const JointVector& pose) override;
  RobotState Act(const JointVector& target) override;
  double control_dt() const override { return settings_.driver.control_dt; }

  Go1Driver& driver() { return driver_; }
  const Go1Driver& driver() const { return driver_; }
  ControlTiming timing() const;
  // How late the last Act met its deadline, ms; and the deadlines missed so far.
  double last_lateness_ms() const { return jitter_ms_.empty() ? 0 : jitter_ms_.back(); }
  int64_t missed_deadlines() const { return missed_; }

 private:
  RobotState Read();
  void WaitUntilDeadline();

  Go1RealSettings settings_;
  Go1Driver driver_;
  std::chrono::steady_clock::time_point start_, deadline_;
  std::vector<double> jitter_ms_;
  int64_t steps_ = 0, missed_ = 0;
};

}  // namespace aprl
