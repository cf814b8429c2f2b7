// The ActionLimits of a run: its method's limits settings over its task's action rescale (the trainer and
// the evaluation must execute a policy action the same way).
#pragma once

#include <cstdint>
#include <string>

#include "aprl/agent/agent.h"
#include "aprl/agent/dynamics_model.h"
#include "aprl/agent/replay_buffer.h"
#include "aprl/limits/action_limits.h"
#include "aprl/limits/dynamics_surprise.h"
#include "aprl/limits/limits_settings.h"
#include "aprl/limits/soft_limit.h"
#include "aprl/task/action_rescale.h"
#include "aprl/train/train_settings.h"

namespace aprl {

// ActionLimits whose joint spans are the rescale's distances from the nominal pose to its bounds.
ActionLimits RunActionLimits(const LimitsSettings& settings, const ActionRescale& rescale);

// Whether the method acts through the soft limit A (soft penalty or hard clip), not a box or nothing.
bool UsesSoftLimit(const LimitsSettings& settings);
// A as the logs show it: `soft_limit` for the methods that use it, NaN for the others.
double ShownLimit(const LimitsSettings& settings, double soft_limit);

// The newest stored transition (s, a, s'), whether it ended in a fall, and the step it was taken at.
struct NewestTransition {
  const Eigen::VectorXf& observation;
  const Eigen::VectorXf& action;
  const Eigen::VectorXf& next_observation;
  bool fell = false;
  int64_t step = 0;  // environment steps before it
};

// The surprise Δ for the soft limit's update of this step (Algorithm 1 lines 9-10): the dynamics model's
// error at the newest transition once step ≥ start_training + surprise_start (the released code's EMA
// signal: the recent mean, at falls only), 0 when it does not count (and for methods without A). The
// newest transition's own error goes to *newest_error for the metrics.
double SurpriseSignal(const LimitsSettings& limits, const TrainSettings& train, const NewestTransition& t,
                      const DynamicsModel& model, const ReplayBuffer& buffer, DynamicsSurprise& surprise,
                      double* newest_error);

// limits.fit_steps actor steps (Agent::FitActorToPenalty) at A = soft_limit on observations drawn from
// `buffer` into `batch`, so that a fresh policy explores inside A; the log's line, empty when nothing was
// fitted (a method without the soft penalty, an empty buffer, or 0 steps).
std::string FitPolicyToLimit(const LimitsSettings& limits, double soft_limit, int64_t step,
                             ActionLimits& action_limits, Agent& agent, ReplayBuffer& buffer,
                             TransitionBatch& batch);

}  // namespace aprl
