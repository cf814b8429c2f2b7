// The asynchronous trainer of DESIGN.md §2 for the real Go1 (or its emulator). A control thread runs the
// task at exactly the control period with the newest actor it can take without waiting; a learner thread
// owns every piece of learning state (replay buffer, networks, soft limit, metrics, checkpoints) and updates
// as fast as the CPU allows; the driver's thread keeps the 500 Hz link. The control thread only ever
// exchanges data through PolicySnapshot, TransitionInbox and one atomic (the soft limit), none of which
// makes it wait for the learner.
#pragma once

#include <atomic>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "aprl/agent/agent.h"
#include "aprl/agent/replay_buffer.h"
#include "aprl/core/random.h"
#include "aprl/limits/action_limits.h"
#include "aprl/limits/dynamics_surprise.h"
#include "aprl/limits/soft_limit.h"
#include "aprl/robot/go1/go1_real.h"
#include "aprl/task/go1_walk_task.h"
#include "aprl/train/checkpoint_store.h"
#include "aprl/train/config.h"
#include "aprl/train/interval_metrics.h"
#include "aprl/train/limits_log.h"
#include "aprl/train/metrics_writer.h"
#include "aprl/train/policy_snapshot.h"
#include "aprl/train/transition_inbox.h"

namespace aprl {

// The Go1 link's settings of a run: [real] for the address, safety and estimator, [robot] for the gains,
// torque limits and the control period.
Go1RealSettings RealRobotSettings(const Config& config);

// Asks the operator to do what `request` says (stand the robot up, clear a stop) and waits; returns
// false when the operator gives up (the run then checkpoints and stops).
using OperatorPrompt = std::function<bool(const std::string& request)>;

struct RealTimeOptions {
  // --auto-reset: after a fall, a watchdog or the power limit, wait for the robot to be standing (the
  // emulator stands itself up) instead of asking the operator; a hot joint or the emergency stop still ask.
  bool auto_reset = false;
  // Set (by a second Ctrl-C) to cut short the robot's coming to rest before the program exits.
  const std::atomic<bool>* skip_rest = nullptr;
};

// The run stopped because the link to the robot cannot keep an episode going; the message gives the
// measured loss.
class RobotLinkFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RealTimeTrainer {
 public:
  // Opens the link to config.real's robot and starts the driver (std::runtime_error naming the port);
  // refuses configs the real robot cannot run (InputError naming the key).
  RealTimeTrainer(const Config& config, const std::filesystem::path& run_dir,
                  std::function<void(const std::string&)> log, OperatorPrompt prompt,
                  const RealTimeOptions& options, bool terminal);
  ~RealTimeTrainer();

  // Waits for the robot's first state (std::runtime_error naming the address when none comes).
  void Connect();
  // Continues the learning state of the newest usable checkpoint (the robot starts a fresh episode);
  // returns its step, 0 when there is none. Refused checkpoints go to checkpoints/refused/;
  // CheckpointsRefused (nothing changed) when there are checkpoints and none is usable.
  int64_t ResumeFromCheckpoint();
  // Trains until config.train.steps or until `stop` becomes true (then it checkpoints and returns false).
  // Returns true when the run is complete (final networks and summary.json written).
  bool Run(const std::atomic<bool>& stop);
  // Writes final/ and summary.json from the current learning state: the end of Run, or the ending a resumed
  // run whose steps are all done still lacks.
  void Finish();
  // Called by the learner thread before every update (tests inject a stall with it).
  void set_update_hook(std::function<void()> hook) { update_hook_ = std::move(hook); }

  int64_t step() const { return counters_.step; }
  const RunCounters& counters() const { return counters_; }
  ControlTiming timing() const;
  DriverCounters driver_counters() const { return robot_.driver().counters(); }

 private:
  // control thread
  void ControlLoop(const std::atomic<bool>& stop);
  Eigen::VectorXf ChooseAction(const Eigen::VectorXf& observation, double soft_limit, int64_t step);
  // Relaxes the robot after a fall or a stop, gets it standing (operator or --auto-reset), starts an
  // episode; nullopt when the operator gave up or the run was stopped.
  std::optional<Eigen::VectorXf> StartEpisode(const std::string& why, const std::atomic<bool>& stop);
  // --auto-reset: waits until the robot stands (the emulator put it back); false after real.reset_timeout.
  bool WaitUntilStanding(const std::atomic<bool>& stop);
  bool Halted(const std::atomic<bool>& stop) const { return stop.load() || halt_.load(); }
  // Counts the episode that a driver stop or missing odometry just ended if it lasted under a second;
  // throws RobotLinkFailure, with the link's (or the odometry's) measured loss, after
  // real.max_short_episodes of them in a row (falls neither count nor break the row unless long).
  void CheckEpisodeLength(const std::string& why);
  bool EpisodeUnderASecond() const { return episode_length_ < 1.0 / config_.robot.control_dt; }
  // "; the robot stopped answering ..." when no valid state is arriving, else "".
  std::string SilenceNote() const;
  // Ends the episode in progress in the learner's inbox (its last step was the last one stored).
  void EndEpisodeHere();
  // With real.velocity_source = "odometry": whether the last reading had no fresh odometry; if so the
  // episode ends there without that reading, counted and logged (a run of them stops the run).
  bool OdometryGap();

  // learner thread
  void LearnerLoop();
  // Whether the learning has begun and the updates are below real.max_updates_per_step.
  bool MayUpdate() const;
  void Absorb(const Transition& t);
  // limits.fit_steps actor steps at the current A (run_action_limits.h) before a fresh policy acts (the
  // log names `step`).
  void FitToLimit(int64_t step);
  void Update();
  void EndInterval();
  void SaveCheckpoint();
  // Sits a hot robot down, then damps until it is still, before the run lets go of it (RealTimeOptions).
  void BringToRest();
  void ShowProgress(bool force);
  // Agent updates per environment step of this session since the learning began (1 = the configured utd).
  double UpdatesPerStep() const;
  nlohmann::json TimingJson() const;

  Config config_;
  std::filesystem::path run_dir_;
  std::function<void(const std::string&)> log_;
  OperatorPrompt prompt_;
  RealTimeOptions options_;
  std::function<void()> update_hook_;

  // control thread only
  Go1Real robot_;
  Go1WalkTask task_;
  ActionLimits control_limits_;
  Actor control_actor_;
  MlpWorkspace act_workspace_;
  TanhGaussianSample act_sample_;
  Rng explore_rng_, warmup_rng_;
  uint64_t policy_version_ = 0;
  double episode_return_ = 0;
  int episode_length_ = 0;
  int short_episodes_ = 0;                 // in a row
  std::atomic<int64_t> odometry_gaps_{0};  // episodes ended for missing odometry

  // shared, none of it blocking the control thread
  PolicySnapshot snapshot_;
  TransitionInbox inbox_;
  std::atomic<double> soft_limit_value_;
  std::atomic<int64_t> control_step_{0};
  std::atomic<bool> control_done_{false};
  std::atomic<bool> halt_{false};  // the learner failed: the control thread stops
  std::exception_ptr control_error_;

  // learner thread only
  std::unique_ptr<Agent> agent_;
  ReplayBuffer buffer_;
  SoftLimit soft_limit_;
  ActionLimits action_limits_;
  DynamicsSurprise surprise_;
  double update_limit_ = 0;  // A of the newest step's updates (Algorithm 1 line 8)
  CheckpointStore checkpoints_;
  std::unique_ptr<MetricsWriter> metrics_writer_;
  std::unique_ptr<LimitsLog> limits_log_;
  ProgressLine progress_;
  IntervalMetrics interval_;
  RunCounters counters_;
  TransitionBatch batch_;
  std::vector<double> lateness_ms_;  // this session's control deadlines
  int64_t missed_deadlines_ = 0;
  int64_t session_start_step_ = 0, session_start_updates_ = 0;
  double session_start_ = 0, interval_start_ = 0, last_progress_ = 0, wall_at_session_start_ = 0;
  double last_checkpoint_ = 0;       // Now() of the newest checkpoint (real.checkpoint_seconds)
  nlohmann::json earlier_sessions_;  // the timing summed over the sessions before this one (null: none)
};

}  // namespace aprl
