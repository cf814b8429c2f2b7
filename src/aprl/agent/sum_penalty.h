// The sum of two actor penalties, so that the soft limit's penalty can be combined with another one (the
// safety critic's, the fine-tuning anchor's) behind the one ActionPenalty an agent update takes.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "aprl/agent/action_penalty.h"

namespace aprl {

// P = P_a + P_b (either may be null), e.g. a soft-limit penalty and the safety penalty together.
class SumPenalty : public ActionPenalty {
 public:
  SumPenalty(const ActionPenalty* a, const ActionPenalty* b) : a_(a), b_(b) {}

  void Evaluate(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const override;
  void EvaluateSampled(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                       const Eigen::MatrixXf& noise, Eigen::RowVectorXf& penalty,
                       Eigen::MatrixXf& gradient) const override;

  void set(const ActionPenalty* a, const ActionPenalty* b) {
    a_ = a;
    b_ = b;
  }

 private:
  using Term = std::function<void(const ActionPenalty*, Eigen::RowVectorXf&, Eigen::MatrixXf&)>;
  // a_ + b_, each term evaluated by `evaluate` (zero when both are null).
  void Sum(const Term& evaluate, const Eigen::MatrixXf& actions, Eigen::RowVectorXf& penalty,
           Eigen::MatrixXf& gradient) const;

  const ActionPenalty* a_;
  const ActionPenalty* b_;
  mutable Eigen::RowVectorXf penalty_b_;  // scratch for the second term, reused across calls
  mutable Eigen::MatrixXf gradient_b_;
};

}  // namespace aprl
