#include "aprl/limits/action_limits.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "aprl/limits/gated_l1_penalty.h"
#include "aprl/limits/hinge_penalty.h"

namespace aprl {
namespace {

// The warm-up's occasional wider random actions (spec §6.6): 1.5 A, never beyond the action space.
constexpr double kExplorationScale = 1.5;

}  // namespace

ActionLimits::ActionLimits(const LimitsSettings& settings, const Eigen::VectorXf& joint_span_below,
                           const Eigen::VectorXf& joint_span_above)
    : settings_(settings) {
  if (settings.mode == "soft") {
    mode_ = Mode::kSoft;
  } else if (settings.mode == "hard") {
    mode_ = Mode::kHard;
  } else if (settings.mode == "box") {
    mode_ = Mode::kBox;
  } else if (settings.mode == "none") {
    mode_ = Mode::kNone;
  } else {
    throw std::invalid_argument("limits.mode must be one of soft, hard, box, none; got \"" + settings.mode +
                                "\"");
  }
  if (mode_ == Mode::kSoft) {
    const auto weight = static_cast<float>(settings.penalty_weight);
    const auto limit = static_cast<float>(settings.start);
    if (settings.penalty == "hinge") {
      penalty_ = std::make_unique<HingePenalty>(weight, limit);
    } else if (settings.penalty == "gated_l1") {
      penalty_ = std::make_unique<GatedL1Penalty>(weight, limit);
    } else {
      throw std::invalid_argument("limits.penalty must be hinge or gated_l1; got \"" + settings.penalty +
                                  "\"");
    }
  }
  if (joint_span_below.size() != joint_span_above.size() || joint_span_below.size() == 0) {
    throw std::invalid_argument("ActionLimits: the spans below and above need one positive value per joint");
  }
  if (!(joint_span_below.array() > 0).all() || !(joint_span_above.array() > 0).all()) {
    throw std::invalid_argument("ActionLimits: every joint span must be positive");
  }
  const Eigen::Index n = joint_span_below.size();
  box_lower_.resize(n);
  box_upper_.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    // a = r / span reaches nominal ± r exactly, because the rescale is linear on each side of a = 0.
    const auto range = static_cast<float>(settings.restricted_range[j % 3]);
    box_lower_[j] = std::max(-1.0f, -range / joint_span_below[j]);
    box_upper_[j] = std::min(1.0f, range / joint_span_above[j]);
  }
}

const ActionPenalty* ActionLimits::Penalty(double soft_limit) {
  if (!penalty_) return nullptr;
  penalty_->set_soft_limit(static_cast<float>(soft_limit));
  return penalty_.get();
}

void ActionLimits::ConstrainInPlace(Eigen::Ref<Eigen::VectorXf> action, double soft_limit) const {
  if (mode_ == Mode::kHard) {
    const auto a = static_cast<float>(soft_limit);
    action = action.cwiseMax(-a).cwiseMin(a);
  }
}

Eigen::VectorXf ActionLimits::Executed(const Eigen::VectorXf& action) const {
  if (mode_ != Mode::kBox) return action;
  // Linear on each side of a = 0, like the task's rescale, so a maps to nominal + a · r_j.
  return (action.array() >= 0).select(action.cwiseProduct(box_upper_), -action.cwiseProduct(box_lower_));
}

Eigen::VectorXf ActionLimits::Constrain(const Eigen::VectorXf& action, double soft_limit) const {
  Eigen::VectorXf out = action;
  ConstrainInPlace(out, soft_limit);
  return out;
}

void ActionLimits::RandomActionInto(double soft_limit, double exploration_eps, Rng& rng,
                                    Eigen::VectorXf& action) const {
  const Eigen::Index n = box_lower_.size();
  action.resize(n);
  switch (mode_) {
    case Mode::kSoft:
    case Mode::kHard: {
      const double scale =
          rng.Uniform() < exploration_eps ? std::min(1.0, kExplorationScale * soft_limit) : soft_limit;
      for (Eigen::Index j = 0; j < n; ++j) action[j] = static_cast<float>(scale * rng.Uniform(-1.0, 1.0));
      break;
    }
    case Mode::kBox:
    case Mode::kNone:
      for (Eigen::Index j = 0; j < n; ++j) action[j] = static_cast<float>(rng.Uniform(-1.0, 1.0));
      break;
  }
}

Eigen::VectorXf ActionLimits::RandomAction(double soft_limit, double exploration_eps, Rng& rng) const {
  Eigen::VectorXf action;
  RandomActionInto(soft_limit, exploration_eps, rng, action);
  return action;
}

double ActionLimits::FractionOutside(const Eigen::MatrixXf& actions, double soft_limit) {
  if (actions.size() == 0) return 0.0;
  const auto outside = (actions.array().abs() > static_cast<float>(soft_limit)).count();
  return static_cast<double>(outside) / static_cast<double>(actions.size());
}

}  // namespace aprl
