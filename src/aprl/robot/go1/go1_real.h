// The real Go1 (or its emulator) behind the Robot interface: the driver's 500 Hz link underneath (and its
// velocity estimate from every state), and a steady 20 Hz schedule: Act sends the target at once and
// returns the reading at the next control deadline, counting the deadlines it missed.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "aprl/robot/go1/go1_driver.h"
#include "aprl/robot/odometry_receiver.h"
#include "aprl/robot/robot.h"

namespace aprl {

struct Go1RealSettings {
  Go1DriverSettings driver;          // its estimator gives the body velocity
  double stand_seconds = 1.0;        // Reset blends from the measured pose to the requested one over this
  double first_state_timeout = 2.0;  // s Reset waits for the robot's first state (and fresh odometry)
  // receive the odometry stream, to measure the estimator against it
  bool odometry = false;
  // the body velocity is the odometry's, not the estimator's (needs odometry)
  bool use_odometry = false;
  OdometrySettings odometry_stream;
};

// The velocity estimator's error against odometry over the control steps that had both, m/s.
struct EstimatorError {
  int64_t samples = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_squares = Eigen::Vector3d::Zero();
  void Add(const Eigen::Vector3d& error) {
    ++samples;
    sum += error;
    sum_squares += error.cwiseAbs2();
  }
  Eigen::Vector3d bias() const {
    return samples > 0 ? Eigen::Vector3d(sum / samples) : Eigen::Vector3d::Zero();
  }
  Eigen::Vector3d rmse() const {
    return samples > 0 ? Eigen::Vector3d((sum_squares / samples).cwiseSqrt()) : Eigen::Vector3d::Zero();
  }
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
  // With use_odometry: waits up to first_state_timeout for a fresh odometry sample; std::runtime_error
  // naming the port when none has ever come.
  void WaitForOdometry();
  // Waits for the robot's state (WaitForState) and odometry (WaitForOdometry), then moves to `pose` over
  // stand_seconds; a fresh velocity estimate.
  RobotState Reset(const JointVector& pose) override;
  RobotState Act(const JointVector& target) override;
  double control_dt() const override { return settings_.driver.control_dt; }

  Go1Driver& driver() { return driver_; }
  const Go1Driver& driver() const { return driver_; }
  ControlTiming timing() const;
  // How late the last Act met its deadline, ms; and the deadlines missed so far.
  double last_lateness_ms() const { return jitter_ms_.empty() ? 0 : jitter_ms_.back(); }
  int64_t missed_deadlines() const { return missed_; }
  // With use_odometry: whether the last reading had no odometry within its timeout (its body velocity is
  // then unknown, reported as zero, and must not be used).
  bool odometry_missing() const { return odometry_missing_; }
  // The odometry stream, or nullptr when it is not received.
  const OdometryReceiver* odometry() const { return odometry_.get(); }
  // Safe to call from any thread.
  EstimatorError estimator_error() const {
    std::lock_guard lock(error_mutex_);
    return estimator_error_;
  }

 private:
  RobotState Read();
  void WaitUntilDeadline();

  Go1RealSettings settings_;
  Go1Driver driver_;
  std::unique_ptr<OdometryReceiver> odometry_;
  bool odometry_missing_ = false;
  mutable std::mutex error_mutex_;
  EstimatorError estimator_error_;
  std::chrono::steady_clock::time_point start_, deadline_;
  std::vector<double> jitter_ms_;
  int64_t steps_ = 0, missed_ = 0;
};

}  // namespace aprl
