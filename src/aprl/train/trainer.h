// The synchronous trainer of DESIGN.md §2 for the simulated Go1: one environment step, the soft limit's
// update, one agent update per step; metrics rows, checkpoints, exact resume, and the final networks.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "aprl/agent/agent.h"
#include "aprl/agent/policy_anchor.h"
#include "aprl/agent/replay_buffer.h"
#include "aprl/agent/safety_critic.h"
#include "aprl/agent/sum_penalty.h"
#include "aprl/core/random.h"
#include "aprl/limits/action_limits.h"
#include "aprl/limits/dynamics_surprise.h"
#include "aprl/limits/soft_limit.h"
#include "aprl/robot/mujoco_go1.h"
#include "aprl/task/go1_walk_task.h"
#include "aprl/train/checkpoint_store.h"
#include "aprl/train/config.h"
#include "aprl/train/interval_metrics.h"
#include "aprl/train/learner_files.h"
#include "aprl/train/limits_log.h"
#include "aprl/train/metrics_writer.h"
#include "aprl/train/progress_text.h"

namespace aprl {

// What a run's ending delivers: the policy of final/ (null: the trainer's own, of the last step) and what it
// adds to summary.json (e.g. {"eval": ...}).
struct RunEnding {
  std::unique_ptr<Agent> policy;
  int64_t policy_step = 0;  // the step of `policy`
  nlohmann::json summary = nlohmann::json::object();
};

class Trainer {
 public:
  // A trainer for the run folder `run_dir` (created by CreateRunFolder) with `config`. `log` gets progress
  // lines and notices; `terminal` chooses an updating progress line over plain lines.
  Trainer(const Config& config, const std::filesystem::path& run_dir,
          std::function<void(const std::string&)> log, bool terminal);
  ~Trainer();

  // Continues from the newest usable checkpoint of the run folder, if there is one; returns its step (0 when
  // the folder has no checkpoint). Refused checkpoints are reported through `log` and moved to
  // checkpoints/refused/; CheckpointsRefused (nothing changed) when there are checkpoints and none is usable.
  int64_t ResumeFromCheckpoint();
  // Fine-tuning: takes the learning state of another run's `checkpoint` (networks, optimisers, replay
  // buffer, limit state, counters) into this trainer's own environment, where the robot starts a fresh
  // episode, and saves it as this run's first checkpoint so the run resumes like any other. `checkpoint`
  // must have been checked (CheckpointStore::LatestValid or Verify), as for a resume. Returns the step.
  int64_t ContinueFrom(const std::filesystem::path& checkpoint);
  // Called after every environment step with the new step count (e.g. to record a video clip).
  void set_step_hook(std::function<void(int64_t)> hook) { step_hook_ = std::move(hook); }
  // The end of the run, given the last step's agent: the policy final/ delivers and what summary.json adds.
  void set_ending(std::function<RunEnding(Agent&)> ending) { ending_ = std::move(ending); }
  // Trains until config.train.steps, or until `stop` becomes true or the step reaches `pause_at` (if > 0):
  // then it checkpoints and returns false. Returns true when the run is complete: the ending (evaluation),
  // final/ published, then summary.json, the mark of a complete run, in one write. A run resumed at its last
  // step only does what its ending still lacks.
  bool Run(const std::atomic<bool>& stop, int64_t pause_at = 0);

  int64_t step() const { return counters_.step; }
  Agent& agent() { return *agent_; }

 private:
  // The CMDP baseline's fall critic and the penalty it adds to the limits' (safety.weight > 0 only).
  struct Safety {
    Safety(const Config& config, uint64_t seed);
    SafetyCritic critic;
    SafetyPenalty penalty;
    SumPenalty sum{nullptr, nullptr};
  };

  void Step();
  void LoadAnchor();
  Eigen::VectorXf ChooseAction(double soft_limit);
  // One agent update with the actor penalised at `soft_limit` (the step's A of Algorithm 1 line 8).
  void Update(double soft_limit);
  // limits.fit_steps actor steps on the penalty at the current A before a fresh policy acts (the log
  // names `step`).
  void FitToLimit(int64_t step);
  void EndInterval();
  void SaveCheckpoint();
  // `environment` false skips the robot and task state (a checkpoint from another scene).
  void LoadCheckpoint(const std::filesystem::path& checkpoint, bool environment = true);
  nlohmann::json StateJson() const;
  // InputError when a checkpoint's state document is not one this trainer can continue.
  void CheckState(const nlohmann::json& state) const;
  void RestoreStateJson(const nlohmann::json& state, const std::string& origin, bool environment);
  void Finish();
  void ShowProgress(bool force);

  Config config_;
  std::filesystem::path run_dir_;
  std::function<void(const std::string&)> log_;
  std::function<void(int64_t)> step_hook_;
  std::function<RunEnding(Agent&)> ending_;
  MujocoGo1 robot_;
  Go1WalkTask task_;
  std::unique_ptr<Agent> agent_;
  ReplayBuffer buffer_;
  SoftLimit soft_limit_;
  ActionLimits action_limits_;
  DynamicsSurprise surprise_;
  std::unique_ptr<Safety> safety_;
  // With train.finetune_anchor: the agent as the fine-tuning began, whose actor the anchor pulls towards.
  std::unique_ptr<Agent> anchor_agent_;
  std::unique_ptr<PolicyAnchor> anchor_;
  SumPenalty anchor_sum_{nullptr, nullptr};
  Rng warmup_rng_;
  CheckpointStore checkpoints_;
  std::unique_ptr<MetricsWriter> metrics_writer_;
  std::unique_ptr<LimitsLog> limits_log_;
  ProgressLine progress_;
  StepRate rate_;
  IntervalMetrics interval_;
  RunCounters counters_;
  TransitionBatch batch_;
  Eigen::VectorXf observation_;
  double episode_return_ = 0;
  double last_return_ = std::numeric_limits<double>::quiet_NaN();  // of the latest interval that had one
  double last_velocity_ = std::numeric_limits<double>::quiet_NaN();
  int episode_length_ = 0;
  double session_start_ = 0, interval_start_ = 0, last_progress_ = 0, wall_at_session_start_ = 0;
};

}  // namespace aprl
