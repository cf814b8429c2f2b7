#include "aprl/robot/go1/go1_real.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "aprl/core/percentile.h"

namespace aprl {
namespace {

using Clock = std::chrono::steady_clock;

// The estimator runs on every state, with the released code's process noise per control period.
Go1DriverSettings WithEstimatorPeriod(Go1DriverSettings driver) {
  driver.estimator.noise_period = driver.control_dt;
  return driver;
}

Clock::duration Seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

Go1Real::Go1Real(const Go1RealSettings& settings)
    : settings_(settings), driver_(WithEstimatorPeriod(settings.driver)) {
  if (settings.odometry || settings.use_odometry) {
    odometry_ = std::make_unique<OdometryReceiver>(settings.odometry_stream);
    odometry_->Start();
  }
  driver_.Start();
  start_ = deadline_ = Clock::now();
}

RobotState Go1Real::Read() {
  const std::optional<LowState> state = driver_.LatestState();
  RobotState r = state ? ToRobotState(*state) : RobotState{};
  r.body_velocity = driver_.TakeVelocity();
  odometry_missing_ = false;
  if (odometry_) {
    const std::optional<Eigen::Vector3d> truth = odometry_->TakeVelocity();
    if (truth) {
      r.reference_velocity = *truth;
      std::lock_guard lock(error_mutex_);
      estimator_error_.Add(r.body_velocity - *truth);
    }
    if (settings_.use_odometry) {
      odometry_missing_ = !truth;
      r.body_velocity = truth.value_or(Eigen::Vector3d::Zero());
    }
  }
  r.time = std::chrono::duration<double>(Clock::now() - start_).count();
  return r;
}

void Go1Real::WaitForState() {
  const auto give_up = Clock::now() + Seconds(settings_.first_state_timeout);
  while (!driver_.LatestState()) {
    if (Clock::now() > give_up) {
      char within[32];
      std::snprintf(within, sizeof(within), "%g s", settings_.first_state_timeout);
      throw std::runtime_error("no state from the Go1 at " + settings_.driver.robot_host + ":" +
                               std::to_string(settings_.driver.robot_port) + " within " + within +
                               "; is the robot on, in low-level mode, and the address right?");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void Go1Real::WaitForOdometry() {
  if (!settings_.use_odometry) return;
  const auto give_up = Clock::now() + Seconds(settings_.first_state_timeout);
  double age = 0;
  while (!odometry_->heard(&age) || age > settings_.odometry_stream.timeout) {
    if (Clock::now() > give_up) {
      if (odometry_->heard()) return;  // it has spoken before: the control steps count what is missing
      char within[32];
      std::snprintf(within, sizeof(within), "%g s", settings_.first_state_timeout);
      throw std::runtime_error("no odometry on UDP port " + std::to_string(odometry_->port()) + " within " +
                               within +
                               "; is the tracker's bridge sending to this computer's port "
                               "(real.odometry_port), or use real.velocity_source = \"estimator\"");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

RobotState Go1Real::Reset(const JointVector& pose) {
  WaitForState();
  WaitForOdometry();
  const JointVector from = ToRobotState(*driver_.LatestState()).joint_position;
  const int steps = std::max(1, static_cast<int>(settings_.stand_seconds / control_dt()));
  deadline_ = Clock::now();
  for (int k = 1; k <= steps; ++k) {
    driver_.SetTarget(from + (static_cast<double>(k) / steps) * (pose - from));
    deadline_ += Seconds(control_dt());
    std::this_thread::sleep_until(deadline_);
  }
  driver_.ResetVelocity();
  if (odometry_) odometry_->Reset();
  return Read();
}

void Go1Real::WaitUntilDeadline() {
  deadline_ += Seconds(control_dt());
  const auto now = Clock::now();
  if (now > deadline_) {  // the caller came late: this period is lost, the schedule restarts from now
    ++missed_;
    deadline_ = now;
  } else {
    std::this_thread::sleep_until(deadline_);
  }
  const auto woke = Clock::now();
  const double lateness = std::chrono::duration<double>(woke - deadline_).count();
  jitter_ms_.push_back(1000 * lateness);
  if (lateness > control_dt()) {  // woken a whole period late: that period is lost too
    ++missed_;
    deadline_ = woke;
  }
}

RobotState Go1Real::Act(const JointVector& target) {
  driver_.SetTarget(target);
  WaitUntilDeadline();
  ++steps_;
  return Read();
}

ControlTiming Go1Real::timing() const {
  ControlTiming t;
  t.jitter_p50_ms = Percentile(jitter_ms_, 0.5);
  t.jitter_p99_ms = Percentile(jitter_ms_, 0.99);
  t.jitter_max_ms = jitter_ms_.empty() ? 0 : *std::max_element(jitter_ms_.begin(), jitter_ms_.end());
  t.steps = steps_;
  t.missed_deadlines = missed_;
  return t;
}

}  // namespace aprl
