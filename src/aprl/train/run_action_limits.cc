#include "aprl/train/run_action_limits.h"

#include <cstdio>
#include <limits>

#include "aprl/robot/go1_constants.h"

namespace aprl {
namespace {

// Joint-space distance from the nominal pose to a bound of the rescale, per joint.
Eigen::VectorXf Span(const JointVector& bound) { return (bound - NominalPose()).cwiseAbs().cast<float>(); }

}  // namespace

ActionLimits RunActionLimits(const LimitsSettings& settings, const ActionRescale& rescale) {
  return ActionLimits(settings, Span(rescale.lower()), Span(rescale.upper()));
}

bool UsesSoftLimit(const LimitsSettings& settings) {
  return settings.mode == "soft" || settings.mode == "hard";
}

double ShownLimit(const LimitsSettings& settings, double soft_limit) {
  return UsesSoftLimit(settings) ? soft_limit : std::numeric_limits<double>::quiet_NaN();
}

double SurpriseSignal(const LimitsSettings& limits, const TrainSettings& train, const NewestTransition& t,
                      const DynamicsModel& model, const ReplayBuffer& buffer, DynamicsSurprise& surprise,
                      double* newest_error) {
  *newest_error = surprise.NewestError(model, t.observation, t.action, t.next_observation);
  // Methods that never act through A (box, none) keep its schedule only for the network resets.
  if (!UsesSoftLimit(limits)) return 0;
  if (limits.error_signal == "ema_at_falls") {
    // The released code checks its EMA at every fall, from the first step on.
    return t.fell ? surprise.RecentError(model, buffer) : 0.0;
  }
  return t.step >= train.start_training + limits.surprise_start ? *newest_error : 0.0;
}

std::string FitPolicyToLimit(const LimitsSettings& limits, double soft_limit, int64_t step,
                             ActionLimits& action_limits, Agent& agent, ReplayBuffer& buffer,
                             TransitionBatch& batch) {
  const ActionPenalty* penalty = action_limits.Penalty(soft_limit);
  if (penalty == nullptr || limits.fit_steps == 0 || buffer.size() == 0) return "";
  float first = 0, last = 0;
  for (int k = 0; k < limits.fit_steps; ++k) {
    buffer.Sample(agent.batch_size(), &batch);
    last = agent.FitActorToPenalty(batch.observation, *penalty);
    if (k == 0) first = last;
  }
  char text[160];
  std::snprintf(text, sizeof(text),
                "step %lld: the policy fitted inside A = %.3f (%d actor steps; penalty %.3f -> %.3f)",
                static_cast<long long>(step), soft_limit, limits.fit_steps, first, last);
  return text;
}

}  // namespace aprl
