// The method-specific parts of acting under limits: the penalty the actor is trained with, the clipping of
// actions (hard_constraint), the restricted action space (restricted) and the warm-up's random actions.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "aprl/agent/action_penalty.h"
#include "aprl/core/random.h"
#include "aprl/limits/limits_settings.h"
#include "aprl/limits/soft_limit_penalty.h"

namespace aprl {

class ActionLimits {
 public:
  // `joint_span_below` / `joint_span_above`: per joint, the joint-space distance that a = −1 / +1 reaches
  // from the nominal pose (from the task's rescale), to express the restricted box in action space. Joint j
  // is of type j % 3 (hip, thigh, calf), the order of restricted_range. Throws std::invalid_argument for an
  // unknown mode or penalty, spans of different sizes or a span that is not positive.
  ActionLimits(const LimitsSettings& settings, const Eigen::VectorXf& joint_span_below,
               const Eigen::VectorXf& joint_span_above);

  // The penalty for the actor at limit A, or null when the mode has none (box, none, hard). The returned
  // object is owned here and its limit changes with the next call.
  const ActionPenalty* Penalty(double soft_limit);
  // The action stored (and learned from) for a policy action at limit A: hard clips to ±A, the other modes
  // leave it unchanged.
  Eigen::VectorXf Constrain(const Eigen::VectorXf& action, double soft_limit) const;
  // The same in place, without allocating (the per-step path).
  void ConstrainInPlace(Eigen::Ref<Eigen::VectorXf> action, double soft_limit) const;
  // The action sent to the task for a stored action. In box mode the policy's whole range [−1, 1] spans the
  // restricted box (a = ±1 reaches nominal ± r_j), as in the prior system whose action space was the box:
  // clipping the policy instead leaves the critic untrained where the policy acts. Identity otherwise.
  Eigen::VectorXf Executed(const Eigen::VectorXf& action) const;
  // A warm-up action: uniform in the allowed range (soft and hard modes: ±A, or ±min(1, 1.5 A) with
  // probability exploration_eps; box and none: [−1, 1], which box mode executes inside the box).
  Eigen::VectorXf RandomAction(double soft_limit, double exploration_eps, Rng& rng) const;
  // The same into `action` (resized to the action size only if needed).
  void RandomActionInto(double soft_limit, double exploration_eps, Rng& rng, Eigen::VectorXf& action) const;
  // Share of the columns' entries with |a| > A (diagnostic of the soft limit); 0 for no entries.
  static double FractionOutside(const Eigen::MatrixXf& actions, double soft_limit);

  // Action-space bounds of the restricted box (a_min_j = −r_j / span_below_j, a_max_j = r_j / span_above_j,
  // capped to [−1, 1]).
  const Eigen::VectorXf& box_lower() const { return box_lower_; }
  const Eigen::VectorXf& box_upper() const { return box_upper_; }

 private:
  enum class Mode { kSoft, kHard, kBox, kNone };

  LimitsSettings settings_;
  Mode mode_;
  std::unique_ptr<SoftLimitPenalty> penalty_;
  Eigen::VectorXf box_lower_, box_upper_;  // action-space bounds of the restricted box
};

}  // namespace aprl
