// The method-specific parts of acting under limits: the penalty the actor is trained with, the clipping of
// executed actions (hard_constraint, restricted) and the warm-up's random actions.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "aprl/agent/action_penalty.h"
#include "aprl/core/random.h"
#include "aprl/limits/limits_settings.h"

namespace aprl {

// A penalty whose soft limit the trainer updates every step.
class SoftLimitPenalty : public ActionPenalty {
 public:
  virtual void set_soft_limit(float soft_limit) = 0;
};

class ActionLimits {
 public:
  // `joint_span_below` / `joint_span_above`: per joint, the joint-space distance that a = −1 / +1 reaches
  // from the nominal pose (from the task's rescale), to express the restricted box in action space.
  ActionLimits(const LimitsSettings& settings, const Eigen::VectorXf& joint_span_below,
               const Eigen::VectorXf& joint_span_above);

  // The penalty for the actor at limit A, or null when the mode has none.
  const ActionPenalty* Penalty(double soft_limit);
  // The action actually executed (and stored) for a policy action at limit A.
  Eigen::VectorXf Constrain(const Eigen::VectorXf& action, double soft_limit) const;
  // A warm-up action: uniform in the allowed range (soft and hard modes: ±A, or ±min(1, 1.5 A) with
  // probability exploration_eps; box: the box; none: [−1, 1]).
  Eigen::VectorXf RandomAction(double soft_limit, double exploration_eps, Rng& rng) const;
  // Share of the columns' entries with |a| > A (diagnostic of the soft limit).
  static double FractionOutside(const Eigen::MatrixXf& actions, double soft_limit);

 private:
  LimitsSettings settings_;
  std::unique_ptr<SoftLimitPenalty> penalty_;
  Eigen::VectorXf box_lower_, box_upper_;  // action-space bounds of the restricted box
};

}  // namespace aprl
