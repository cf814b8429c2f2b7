// Settings of `aprl robot`: where the Go1 is, the driver's safety layer, the velocity estimator's noise and
// the real-time trainer's threads. Gains, torque limits and the control period come from [robot]. Defaults
// are the real Go1's (spec §7.1-§7.3) and the safety choices of go1/safety_layer.h.
#pragma once

#include <string>

#include "aprl/robot/go1/wire_format.h"

namespace aprl {

struct RealSettings {
  std::string host = go1::kRobotAddress;  // the Go1's low-level address
  int port = go1::kRobotPort;             // its UDP port
  int local_port = go1::kLocalPort;       // ours (0: any free port)
  int state_size = go1::kStateSize;       // state packet length: 820, or 807 for the shorter firmware form
  int driver_priority = 80;               // SCHED_FIFO priority of the 500 Hz driver thread (0: normal)
  int control_priority = 70;              // SCHED_FIFO priority of the 20 Hz control thread (0: normal)
  double stand_seconds = 1.0;             // each episode starts by blending to the nominal pose over this, s
  double first_state_timeout = 2.0;       // s to wait for the robot's first state
  double max_power = 500.0;               // W of Σ|τ·q̇|: above, damping
  double max_temperature = 60.0;          // °C: above, sit down and wait for the operator
  double state_timeout = 0.020;           // s without a valid state: damping
  double max_state_delay = 0.050;         // s a state may arrive later than the link's usual: above, damping
  double target_timeout = 0.200;          // s without a new target: damping
  double pause_threshold = 0.5;           // the remote's right stick up past this pauses collection
  double estimator_process_noise = 0.0306;       // Kalman Q per step
  double estimator_measurement_noise = 0.00621;  // Kalman R
  bool estimator_include_rotation = true;        // gyro × foot position in the leg-kinematics velocity
  // below this share of the robot's weight on the feet (with gravity felt) the trunk rests on the ground and
  // the legs' velocity is taken as zero (see VelocityEstimatorSettings); 0 = off, the released estimator
  double estimator_support_fraction = 0.5;
  // the body velocity of the observation and reward: "estimator" (the Kalman filter above, from the robot's
  // own sensors) or "odometry" (an external tracker's stream on odometry_port: docs/real_robot.md)
  std::string velocity_source = "estimator";
  // UDP port the odometry stream arrives on; 0: none. With the estimator as the source, a stream still
  // measures the estimator's error (summary.json, "odometry")
  int odometry_port = 0;
  double odometry_timeout = 0.1;  // s: a control step whose newest odometry is older ends the episode
  bool odometry_from_pose = false;  // differentiate the stream's pose even when it carries a velocity
  // the learner's ceiling, in agent updates (each utd critic steps of the learner) per environment step: it
  // updates as fast as it can up to this, so it never trains harder on the data than the method's ratio (e.g.
  // while the robot waits for the operator); 0 = no ceiling
  double max_updates_per_step = 1.0;
  double reset_timeout = 30.0;  // --auto-reset: s to wait for the robot to stand before asking the operator
  // episodes in a row that end within a second before the run stops: the link cannot hold the robot (e.g. it
  // loses most states), and standing it up again would only repeat that
  int max_short_episodes = 5;
  double rest_timeout = 10.0;  // s the exit waits, damping, for the robot to be still before letting go
  // a checkpoint at least this often, s, besides train.checkpoint_every: robot time is what a crash loses
  double checkpoint_seconds = 60.0;
};

}  // namespace aprl
