// The config's key table: every key with its field, allowed range and the comment that configs/aprl.toml
// and `aprl show-config` print; one AddXKeys per settings struct. Declared in config.h (BuildSchema).
#include <limits>
#include <string>

#include "aprl/train/config.h"

namespace aprl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void AddRunKeys(ConfigSchema& s, RunSettings& c) {
  s.AddInt("run.seed", &c.seed, 0, std::numeric_limits<int>::max(), "seed of every random generator");
}

void AddRobotKeys(ConfigSchema& s, RobotSettings& c) {
  s.AddDouble("robot.kp", &c.kp, 0.0, 200.0, "PD position gain, N·m/rad");
  s.AddDouble("robot.kd", &c.kd, 0.0, 20.0, "PD velocity gain, N·m·s/rad");
  s.AddDouble("robot.power_protect_factor", &c.power_protect_factor, 0.05, 1.0,
              "torque limit as a fraction of the actuator limit");
  s.AddDoubleArray3("robot.actuator_torque_limit", &c.actuator_torque_limit, 0.1, 100.0,
                    "actuator torque limits of hip, thigh, calf, N·m");
  s.AddDouble("robot.control_dt", &c.control_dt, 0.005, 1.0, "control period, s");
  s.AddDouble("robot.interpolation_fraction", &c.interpolation_fraction, 0.01, 100.0,
              "share of the set-point change reached at the end of a control period");
}

void AddSimKeys(ConfigSchema& s, SimSettings& c) {
  s.AddString("sim.scene", &c.scene, {}, "MJCF scene file");
  s.AddDouble("sim.physics_dt", &c.physics_dt, 1e-4, 0.05, "MuJoCo time step, s");
  s.AddDouble("sim.sensor_latency", &c.sensor_latency, 0.0, 0.5, "age of every sensor reading, s");
  s.AddDouble("sim.push_force_fraction", &c.push_force_fraction, 0.0, 1.0,
              "random horizontal push as a fraction of body weight; 0 = off");
  s.AddInt("sim.push_interval_steps", &c.push_interval_steps, 1, 1000000,
           "control steps between new push directions");
  s.AddInt("sim.noslip_iterations", &c.noslip_iterations, 0, 1000,
           "MuJoCo noslip passes; 0 lets standing feet creep, each pass costs ~1/4 of a step");
  s.AddDouble("sim.impratio", &c.impratio, 0.01, 1e6,
              "frictional-to-normal contact impedance ratio; reference 100 (3x slower Newton)");
  s.AddDouble("sim.solver_tolerance", &c.solver_tolerance, 0.0, 1.0,
              "MuJoCo Newton solver tolerance; reference 1e-8");
  s.AddInt("sim.terrain_seed", &c.terrain_seed, 0, std::numeric_limits<int>::max(),
           "grass scene: seed of the bumps and patch frictions");
  s.AddDouble("sim.terrain_friction_min", &c.terrain_friction_min, 0.01, 10.0,
              "grass scene: lowest patch friction");
  s.AddDouble("sim.terrain_friction_max", &c.terrain_friction_max, 0.01, 10.0,
              "grass scene: highest patch friction");
}

void AddTaskKeys(ConfigSchema& s, TaskSettings& c) {
  s.AddDouble("task.action_range", &c.action_range, 0.01, 1.0,
              "share of the joint range around the nominal pose that actions reach");
  s.AddDouble("task.filter_cutoff_hz", &c.filter_cutoff_hz, 0.0, 1000.0,
              "low-pass cut-off of the joint targets, Hz; 0 = no filter");
  s.AddDouble("task.velocity_noise_std", &c.velocity_noise_std, 0.0, 10.0,
              "Gaussian noise on the observed body velocity, m/s");
  s.AddDouble("task.max_abs_roll_deg", &c.max_abs_roll_deg, 1.0, 180.0, "fall when |roll| exceeds this");
  s.AddDouble("task.min_pitch_deg", &c.min_pitch_deg, -180.0, -1.0, "fall when pitch is below this");
  s.AddDouble("task.max_pitch_deg", &c.max_pitch_deg, 1.0, 180.0, "fall when pitch is above this");
  s.AddInt("task.max_episode_steps", &c.max_episode_steps, 0, std::numeric_limits<int>::max(),
           "truncate episodes after this many steps; 0 = never");
  s.AddBool("task.hold_heading", &c.hold_heading,
            "hold the start heading: heading error and yaw rate observed, speed paid along it");
  s.AddDouble(
      "task.path_lookahead", &c.path_lookahead, 0.0, 100.0,
      "with task.hold_heading: the heading aims at the start path this far ahead, m; 0 = start heading");
}

void AddRewardKeys(ConfigSchema& s, RewardSettings& c) {
  s.AddDouble("reward.target_velocity", &c.target_velocity, 0.0, 10.0, "forward speed of full reward, m/s");
  s.AddDouble("reward.velocity_weight", &c.velocity_weight, 0.0, 1000.0, "velocity × upright term");
  s.AddDouble("reward.pose_weight", &c.pose_weight, 0.0, 1000.0, "pose term");
  s.AddDouble("reward.smooth_torque_weight", &c.smooth_torque_weight, 0.0, 10.0, "torque change term");
  s.AddDouble("reward.roll_rate_weight", &c.roll_rate_weight, 0.0, 100.0, "roll rate term");
  s.AddDouble("reward.pitch_rate_weight", &c.pitch_rate_weight, 0.0, 100.0, "pitch rate term");
  s.AddDouble("reward.yaw_change_weight", &c.yaw_change_weight, 0.0, 100.0, "heading-keeping term");
  s.AddInt("reward.yaw_change_window", &c.yaw_change_window, 1, 1000,
           "control steps averaged by the heading-keeping term");
  s.AddDouble("reward.heading_margin_deg", &c.heading_margin_deg, 0.1, 180.0,
              "with task.hold_heading: heading error at which the heading term is 0.2, degrees");
  s.AddDouble("reward.lateral_weight", &c.lateral_weight, 0.0, 10.0,
              "share of the speed across the heading taken off the paid forward speed; 0 = off");
  s.AddDouble("reward.action_cost_weight", &c.action_cost_weight, 0.0, 1000.0,
              "quadratic action cost −w·‖a‖² (reward_reg preset); 0 = off");
}

void AddAgentKeys(ConfigSchema& s, AgentSettings& c) {
  s.AddString("agent.algorithm", &c.algorithm, kAlgorithms,
              "the learner: droq (the paper's DroQ-style SAC) or crossq; its keys are in [droq] or [crossq]");
  s.AddInt("agent.num_critics", &c.num_critics, 1, 16, "critics in the ensemble");
  s.AddIntList("agent.dynamics_hidden", &c.dynamics_hidden, 1, 4096, "dynamics model layer widths");
  s.AddDouble("agent.dynamics_lr", &c.dynamics_lr, 0.0, 1.0, "dynamics model learning rate");
  s.AddDouble("agent.discount", &c.discount, 0.0, 1.0, "discount factor γ");
  s.AddDouble("agent.init_temperature", &c.init_temperature, 1e-8, 100.0, "initial temperature α");
  s.AddDouble("agent.target_entropy", &c.target_entropy, -1000.0, 1000.0, "target policy entropy");
  s.AddInt("agent.replay_capacity", &c.replay_capacity, 1, 100000000, "replay buffer capacity, transitions");
  s.AddInt("agent.threads", &c.threads, 1, 256, "worker threads of the learner");
  s.AddString("agent.matmul", &c.matmul, kMatmulKernelNames,
              "matrix products: eigen, onednn (FP32), onednn_bf16 (the critics' operands in BF16)");
}

// The keys both learners have, each in its own section.
void AddLearnerKeys(ConfigSchema& s, const std::string& section, LearnerSettings& c) {
  s.AddInt(section + ".utd", &c.utd, 1, 1000, "critic updates per environment step");
  s.AddInt(section + ".batch_size", &c.batch_size, 1, 65536, "transitions per gradient step");
  s.AddIntList(section + ".actor_hidden", &c.actor_hidden, 1, 4096, "actor layer widths");
  s.AddIntList(section + ".critic_hidden", &c.critic_hidden, 1, 4096, "critic layer widths");
  s.AddDouble(section + ".actor_lr", &c.actor_lr, 0.0, 1.0, "actor learning rate");
  s.AddDouble(section + ".critic_lr", &c.critic_lr, 0.0, 1.0, "critic learning rate");
  s.AddDouble(section + ".temperature_lr", &c.temperature_lr, 0.0, 1.0, "temperature learning rate");
  s.AddDouble(section + ".adam_beta1", &c.adam_beta1, 0.0, 0.9999,
              "Adam β1 of the actor, critics and temperature");
}

void AddDroqKeys(ConfigSchema& s, DroqSettings& c) {
  AddLearnerKeys(s, "droq", c.common);
  s.AddDouble("droq.tau", &c.tau, 0.0, 1.0, "Polyak factor of the target critics");
  s.AddDouble("droq.critic_dropout", &c.critic_dropout, 0.0, 0.9, "critic dropout rate");
  s.AddBool("droq.critic_layer_norm", &c.critic_layer_norm, "LayerNorm in the critics");
  s.AddDouble("droq.critic_grad_clip", &c.critic_grad_clip, 0.0, kInf, "critic global-norm clip; 0 = none");
}

void AddCrossqKeys(ConfigSchema& s, CrossqSettings& c) {
  AddLearnerKeys(s, "crossq", c.common);
  s.AddInt("crossq.policy_delay", &c.policy_delay, 1, 1000, "critic steps per actor and temperature step");
  s.AddBool("crossq.actor_batch_renorm", &c.actor_batch_renorm, "batch renormalisation in the actor too");
  s.AddInt("crossq.renorm_warmup", &c.renorm_warmup, 0, std::numeric_limits<int>::max(),
           "statistics updates of plain batch normalisation before renormalising");
  s.AddDouble("crossq.renorm_momentum", &c.renorm_momentum, 0.0, 0.99999,
              "momentum of the running normalisation statistics");
}

void AddLimitsKeys(ConfigSchema& s, LimitsSettings& c) {
  s.AddString("limits.mode", &c.mode, {"soft", "hard", "box", "none"},
              "soft (actor penalty at A), hard (clip at ±A), box (policy range spans nominal ± "
              "restricted_range), none");
  s.AddDouble("limits.start", &c.start, 0.0, 1.0, "A_start, the soft limit when growth begins, in (0, 1]");
  s.AddDouble("limits.end", &c.end, 0.0, 1.0, "A_end, the soft limit when growth is complete, in (0, 1]");
  s.AddInt("limits.growth_steps", &c.growth_steps, 1, std::numeric_limits<int>::max(),
           "N, environment steps from A_start to A_end");
  s.AddBool("limits.adaptive", &c.adaptive, "shrink the limit on dynamics-model surprise");
  s.AddString("limits.error_signal", &c.error_signal, {"newest", "ema_at_falls"},
              "newest transition's error (paper) or EMA of the recent-256 error at falls (released code)");
  s.AddString("limits.error_normalization", &c.error_normalization, {"none", "observation_std"},
              "scale of each dimension's squared error: none, or the running std of the observation");
  s.AddDouble("limits.shrink_threshold", &c.shrink_threshold, 0.0, kInf,
              "Δ_M, surprise that shrinks the limit");
  s.AddDouble("limits.shrink_factor", &c.shrink_factor, 0.0, 1.0,
              "on surprise growth restarts from this × A");
  s.AddBool("limits.restart_from_start", &c.restart_from_start,
            "on surprise restart growth from A_start instead (released code)");
  s.AddDouble("limits.min_restart", &c.min_restart, 0.0, 1.0,
              "floor of the value growth restarts from after a shrink; 0 = Algorithm 1 as written");
  s.AddInt("limits.shrink_cooldown", &c.shrink_cooldown, 0, std::numeric_limits<int>::max(),
           "steps of growth after a shrink or reset before a surprise may shrink again; 0 = Algorithm 1");
  s.AddInt("limits.recovery_steps", &c.recovery_steps, 0, std::numeric_limits<int>::max(),
           "R, steps over which A climbs back to the growth schedule after a shrink; 0 = Algorithm 1 (a "
           "fresh N-step ramp from the shrunk value)");
  s.AddDouble("limits.calm_growth", &c.calm_growth, 1.0, 1000.0,
              "schedule steps per environment step while the robot has not fallen for calm_steps steps "
              "(adaptive, recovery_steps > 0); 1 = the fixed schedule");
  s.AddInt("limits.calm_steps", &c.calm_steps, 0, std::numeric_limits<int>::max(),
           "environment steps without a fall before the schedule grows calm_growth times faster");
  s.AddBool("limits.shrink_at_falls", &c.shrink_at_falls,
            "whether a fall's own transition may shrink the limit; true = Algorithm 1");
  s.AddDouble("limits.threshold_z", &c.threshold_z, 0.0, 100.0,
              "shrink at max(Δ_M, exp(μ + z·σ)) of the running log-surprise; 0 = the fixed Δ_M");
  s.AddInt("limits.threshold_halflife", &c.threshold_halflife, 1, std::numeric_limits<int>::max(),
           "steps: half-life of the running log-surprise statistics of threshold_z");
  s.AddDouble("limits.level_shift", &c.level_shift, 0.0, 1000.0,
              "shrink when the recent surprise level reaches this × its long-run level (above 1); 0 = off");
  s.AddInt("limits.level_halflife", &c.level_halflife, 1, std::numeric_limits<int>::max(),
           "steps: half-life of the recent surprise level of level_shift");
  s.AddInt("limits.surprise_start", &c.surprise_start, 0, std::numeric_limits<int>::max(),
           "training steps before a surprise may shrink the limit");
  s.AddInt("limits.fit_steps", &c.fit_steps, 0, 1000000,
           "actor steps on the limit's penalty alone before a fresh policy first acts; 0 = off (Algorithm 1)");
  s.AddInt("limits.reset_interval", &c.reset_interval, 0, std::numeric_limits<int>::max(),
           "∇_M: reset the networks when steps since a shrink × utd exceed it; 0 = never");
  s.AddString("limits.penalty", &c.penalty, {"hinge", "gated_l1"},
              "hinge σ Σ max(0, |aᵢ| − A) (paper) or gated_l1 σ ‖a‖₁ if any |aᵢ| > A (released code)");
  s.AddDouble("limits.penalty_weight", &c.penalty_weight, 0.0, 1e6, "σ, weight of the actor penalty");
  s.AddDoubleArray3("limits.restricted_range", &c.restricted_range, 0.0, 3.2,
                    "box mode: rad around the nominal pose of hip, thigh, calf");
}

void AddSafetyKeys(ConfigSchema& s, SafetySettings& c) {
  s.AddDouble("safety.weight", &c.weight, 0.0, 1e6,
              "actor penalty weight on the predicted fall probability; 0 = off");
  s.AddDouble("safety.discount", &c.discount, 0.0, 1.0, "discount of the fall signal γ_safe");
  s.AddIntList("safety.hidden", &c.hidden, 1, 4096, "safety critic layer widths");
  s.AddDouble("safety.lr", &c.lr, 0.0, 1.0, "safety critic learning rate");
  s.AddDouble("safety.tau", &c.tau, 0.0, 1.0, "Polyak factor of the target safety critic");
  s.AddInt("safety.updates_per_step", &c.updates_per_step, 1, 1000,
           "safety critic updates per environment step (at most the learner's utd)");
}

void AddTrainKeys(ConfigSchema& s, TrainSettings& c) {
  const int kMax = std::numeric_limits<int>::max();
  s.AddInt("train.steps", &c.steps, 1, kMax, "environment steps of the run");
  s.AddInt("train.start_training", &c.start_training, 0, kMax, "random-action steps before updates start");
  s.AddDouble("train.exploration_eps", &c.exploration_eps, 0.0, 1.0,
              "warm-up chance of random actions scaled by 1.5 A");
  s.AddInt("train.log_every", &c.log_every, 1, kMax, "steps per metrics row");
  s.AddInt("train.checkpoint_every", &c.checkpoint_every, 1, kMax, "steps between checkpoints");
  s.AddInt("train.keep_checkpoints", &c.keep_checkpoints, 1, 100, "newest checkpoints kept");
  s.AddDouble("train.eval_seconds", &c.eval_seconds, 0.0, 3600.0, "deterministic evaluation at the end, s");
  s.AddInt("train.video_every", &c.video_every, 0, kMax, "steps between video clips in videos/; 0 = none");
  s.AddDouble("train.video_seconds", &c.video_seconds, 0.1, 600.0, "simulated length of each clip, s");
  s.AddInt("train.finetune_start", &c.finetune_start, 0, kMax,
           "step fine-tuning started at (set by aprl finetune); 0 = not a fine-tune");
  s.AddDouble("train.finetune_anchor", &c.finetune_anchor, 0.0, 1e6,
              "aprl finetune: weight of the actor's pull towards the policy it started from; 0 = off");
}

void AddEvalKeys(ConfigSchema& s, EvalSettings& c) {
  s.AddInt("eval.episodes", &c.episodes, 1, 1000, "evaluation episodes, each from the same start");
  s.AddDouble("eval.seconds", &c.seconds, 0.05, 3600.0, "window of the mean forward velocity, s");
  s.AddDouble("eval.path_length", &c.path_length, 0.01, 1000.0, "path to cover along +x, m");
  s.AddDouble("eval.max_seconds", &c.max_seconds, 0.05, 36000.0, "cap of the finish time, s");
  s.AddDouble("eval.max_lateral_drift", &c.max_lateral_drift, 0.01, 100.0,
              "drift off the path that puts the robot back on it, m");
  s.AddBool("eval.report_finish_time", &c.report_finish_time, "report the finish time (off: velocity only)");
  s.AddInt("eval.seed", &c.seed, 0, std::numeric_limits<int>::max() - 1000,
           "episode k's pushes and noise come from seed + k");
  s.AddBool("eval.select_policy", &c.select_policy,
            "deliver the fastest on validation of the last and kept policies; off: the last");
  s.AddInt("eval.validation_seed", &c.validation_seed, 0, std::numeric_limits<int>::max() - 1000,
           "validation episode k's pushes and noise come from validation_seed + k");
}

void AddRealKeys(ConfigSchema& s, RealSettings& c) {
  s.AddString("real.host", &c.host, {}, "the Go1's low-level address");
  s.AddInt("real.port", &c.port, 1, 65535, "the Go1's UDP port");
  s.AddInt("real.local_port", &c.local_port, 0, 65535, "our UDP port (0: any free one)");
  s.AddInt("real.state_size", &c.state_size, 807, 820, "state packet length: 820, or 807");
  s.AddInt("real.driver_priority", &c.driver_priority, 0, 99, "SCHED_FIFO priority of the 500 Hz driver");
  s.AddInt("real.control_priority", &c.control_priority, 0, 99,
           "SCHED_FIFO priority of the 20 Hz control thread");
  s.AddDouble("real.stand_seconds", &c.stand_seconds, 0.05, 60.0, "blend to the nominal pose at reset, s");
  s.AddDouble("real.first_state_timeout", &c.first_state_timeout, 0.01, 600.0,
              "wait for the robot's first state, s");
  s.AddDouble("real.max_power", &c.max_power, 1.0, 5000.0, "mechanical power limit, W (above: damping)");
  s.AddDouble("real.max_temperature", &c.max_temperature, 20.0, 120.0,
              "joint temperature limit, °C (above: sit down)");
  s.AddDouble("real.state_timeout", &c.state_timeout, 0.002, 1.0, "no valid state this long: damping, s");
  s.AddDouble("real.max_state_delay", &c.max_state_delay, 0.001, 10.0,
              "a state later than the link's usual by this: damping, s");
  s.AddDouble("real.target_timeout", &c.target_timeout, 0.06, 10.0, "no new target this long: damping, s");
  s.AddDouble("real.pause_threshold", &c.pause_threshold, 0.0, 1.0, "right stick up past this pauses");
  s.AddDouble("real.estimator_process_noise", &c.estimator_process_noise, 1e-9, 100.0,
              "velocity Kalman filter Q per step");
  s.AddDouble("real.estimator_measurement_noise", &c.estimator_measurement_noise, 1e-9, 100.0,
              "velocity Kalman filter R");
  s.AddBool("real.estimator_include_rotation", &c.estimator_include_rotation,
            "add gyro × foot position to the leg-kinematics velocity");
  s.AddDouble("real.estimator_support_fraction", &c.estimator_support_fraction, 0.0, 2.0,
              "share of the weight on the feet below which the trunk rests on the ground; 0 = off");
  s.AddString("real.velocity_source", &c.velocity_source, {"estimator", "odometry"},
              "body velocity from the Kalman estimator or the odometry stream");
  s.AddInt("real.odometry_port", &c.odometry_port, 0, 65535, "UDP port of the odometry stream (0: none)");
  s.AddDouble("real.odometry_timeout", &c.odometry_timeout, 0.005, 10.0,
              "newest odometry older than this at a control step ends the episode, s");
  s.AddBool("real.odometry_from_pose", &c.odometry_from_pose,
            "differentiate the odometry's pose even when it carries a velocity");
  s.AddDouble("real.max_updates_per_step", &c.max_updates_per_step, 0.0, 1000.0,
              "learner ceiling in agent updates per environment step; 0 = none");
  s.AddDouble("real.reset_timeout", &c.reset_timeout, 0.1, 3600.0,
              "--auto-reset: wait this long for the robot to stand, s");
  s.AddInt("real.max_short_episodes", &c.max_short_episodes, 1, 1000000,
           "episodes in a row ending within a second before the run stops");
  s.AddDouble("real.rest_timeout", &c.rest_timeout, 0.0, 600.0,
              "the exit waits this long, damping, for the robot to be still, s");
  s.AddDouble("real.checkpoint_seconds", &c.checkpoint_seconds, 1.0, 86400.0,
              "a checkpoint at least this often besides train.checkpoint_every, s");
}

}  // namespace

ConfigSchema BuildSchema(Config& config) {
  ConfigSchema schema;
  AddRunKeys(schema, config.run);
  AddRobotKeys(schema, config.robot);
  AddSimKeys(schema, config.sim);
  AddTaskKeys(schema, config.task);
  AddRewardKeys(schema, config.reward);
  AddAgentKeys(schema, config.agent);
  AddDroqKeys(schema, config.agent.droq);
  AddCrossqKeys(schema, config.agent.crossq);
  AddLimitsKeys(schema, config.limits);
  AddSafetyKeys(schema, config.safety);
  AddTrainKeys(schema, config.train);
  AddEvalKeys(schema, config.eval);
  AddRealKeys(schema, config.real);
  return schema;
}

}  // namespace aprl
