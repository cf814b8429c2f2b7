// What one metrics row summarises: means over the steps, updates and finished episodes of a logging
// interval, and the distribution of the dynamics error (the signal the soft limit adapts on).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "aprl/agent/agent.h"
#include "aprl/task/walk_reward.h"

namespace aprl {

// The cumulative counters of a run that a row reports next to the interval's means.
struct RunCounters {
  int64_t step = 0;      // environment steps taken
  int64_t episodes = 0;  // finished episodes
  int64_t falls = 0;
  int64_t updates = 0;   // agent updates (each utd critic steps)
  int64_t shrinks = 0;
  int64_t resets = 0;
  int64_t sim_warnings = 0;  // MuJoCo instabilities (each ends its episode)
  double wall_seconds = 0;  // training time, summed over sessions of a resumed run
};

class IntervalMetrics {
 public:
  // The CSV header: counters, then means, then the timing columns (env_steps_per_s, updates_per_s, wall_s),
  // which are the only ones that differ between an interrupted-and-resumed and an uninterrupted run.
  static std::vector<std::string> Columns();

  // One environment step: true forward velocity, reward terms, the soft limit, the executed action.
  void AddStep(double forward_velocity, const RewardTerms& terms, double soft_limit, const Eigen::VectorXf& action);
  // The surprise signal of the newest transition (when the dynamics model was consulted).
  void AddDynamicsError(double error);
  void AddUpdate(const UpdateInfo& info);
  void AddEpisode(double episode_return, int length);
  // The fall critic's loss (safety_critic preset).
  void AddSafetyLoss(double loss) { safety_loss_.Add(loss); }

  // The row for the interval ending now, and a fresh interval. Rates are over `interval_wall_seconds`.
  std::vector<double> TakeRow(const RunCounters& counters, double interval_wall_seconds);
  // Mean forward velocity and mean episode return of the interval so far (NaN when empty), for progress.
  double forward_velocity() const;
  double episode_return() const;

  // Everything accumulated so far, for checkpoints taken mid-interval.
  std::vector<double> SaveState() const;
  void RestoreState(const std::vector<double>& state);

 private:
  struct Mean {
    double sum = 0;
    int64_t count = 0;
    void Add(double x) { sum += x, ++count; }
    double value() const;
  };
  // Accumulators in the order of SaveState.
  Mean velocity_, soft_limit_, outside_, episode_return_, episode_length_;
  Mean critic_loss_, actor_loss_, penalty_, temperature_, entropy_, q_mean_, dynamics_loss_, safety_loss_;
  std::vector<Mean> terms_ = std::vector<Mean>(kNumRewardTerms);
  std::vector<double> dynamics_errors_;
  int64_t shrinks_at_start_ = 0;  // the run's shrink count when the interval began
};

}  // namespace aprl
