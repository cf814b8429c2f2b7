// The paper's soft-limit penalty on the actor: σ·Σᵢ max(0, |aᵢ| − A) for a soft limit A (Algorithm 1).
// Zero inside the limit and linear outside, so only the excess of each dimension is pushed back.
#pragma once

#include "aprl/limits/soft_limit_penalty.h"

namespace aprl {

class HingePenalty : public SoftLimitPenalty {
 public:
  using SoftLimitPenalty::SoftLimitPenalty;

  // Gradient σ·sign(aᵢ) where |aᵢ| > A, else 0 (the kink at |aᵢ| = A takes the inside value).
  void Evaluate(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const override;
};

}  // namespace aprl
