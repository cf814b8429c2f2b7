// Settings of the Go1 walking task: action pipeline, observation noise, termination and reward weights.
// Defaults follow the paper and spec/reference_behaviour.md §2-§5; `reference.toml` sets the code's values.
#pragma once

namespace aprl {

struct TaskSettings {
  double action_range = 1.0;      // fraction of the joint range around the nominal pose that a = ±1 reaches
  double filter_cutoff_hz = 8.0;  // Butterworth low-pass cut-off at the control rate; 0 turns it off
  double velocity_noise_std = 0.05;  // m/s, Gaussian noise on the observed body velocity
  double max_abs_roll_deg = 30.0;    // fall when |roll| exceeds this
  double min_pitch_deg = -30.0;      // fall when pitch goes below this
  double max_pitch_deg = 30.0;       // fall when pitch goes above this
  int max_episode_steps = 0;         // truncate episodes after this many control steps; 0 = no limit
  // Hold the heading the episode started with: the observation gains the heading error and the yaw rate,
  // the velocity term pays the speed along the start heading and the heading term scores the heading
  // error. Off: the released code's forward-only task, whose target heading is always the current one, so
  // that its policies walk in arcs (2–5 put-backs per 20 s of evaluation, docs/results/README.md).
  bool hold_heading = true;
  // With hold_heading, m: the held heading aims at the start path's axis this far ahead of the robot's
  // projection on it (pure pursuit, turned by at most 10°), so that a small heading bias leaves an offset
  // of lookahead·tan(bias) instead of a drift that grows with the distance walked. Needs the robot's ground
  // position (the simulator has it; the real robot does not, and holds the start heading). 0 = the start
  // heading: the default, because training with 2 m was slower on 3 of 3 screening seeds, while policies
  // trained on the start heading and evaluated with 2 m had no put-back (docs/results/README.md).
  double path_lookahead = 0.0;
};

// Weights of the reward terms of spec §4; each term is reported by name in the step result.
struct RewardSettings {
  double target_velocity = 1.5;         // m/s, forward speed with the full velocity reward
  double velocity_weight = 30.0;        // velocity × upright term at the target speed
  double pose_weight = 2.0;             // pose term: -w·(0.6 - Π tolerance)
  double smooth_torque_weight = 0.005;  // -w·(|Δτ|^1.5 - 150)
  double roll_rate_weight = 0.2;        // 0.5 - w·|ω_x|^1.4
  double pitch_rate_weight = 0.4;       // 0.5 - w·|ω_y|^1.4
  double yaw_change_weight = 4.0;       // w·√N·(0.1 + |v|)·h(mean yaw change over the last N steps)
  int yaw_change_window = 1;            // N, control steps averaged by the yaw-change term
  // With task.hold_heading: the heading error at which the heading term has dropped to 0.2 of 1.1.
  double heading_margin_deg = 10.0;
  // Share of the speed across the (held) heading subtracted from the speed that the velocity term pays:
  // without it, a sideways crab of a few cm/s costs almost nothing and walks the robot off its path.
  // Screened on seeds 5–6 (docs/results/README.md): 1.0 against 0 cut the put-backs per 20 s from 2.3 and
  // 3.3 to 0.7 and 1.0, and the evaluation velocity rose (0.746 → 1.008, 0.691 → 0.950 m/s).
  double lateral_weight = 1.0;
  // −w·‖a‖² of the policy action: the reward_reg baseline's control cost; 0 leaves the paper's reward.
  double action_cost_weight = 0.0;
};

}  // namespace aprl
