// The released code's actor penalty (spec §6.3): σ·Σᵢ |aᵢ| over all dimensions of a sample, applied only when
// some |aᵢ| exceeds the soft limit A. It jumps by at least σ·A at the boundary and pulls every dimension.
#pragma once

#include "aprl/limits/soft_limit_penalty.h"

namespace aprl {

class GatedL1Penalty : public SoftLimitPenalty {
 public:
  using SoftLimitPenalty::SoftLimitPenalty;

  // For a violating sample (any |aᵢ| > A) the penalty is σ‖a‖₁ and the gradient σ·sign(aᵢ) on every
  // dimension; the gate itself carries no gradient, as in the released code. Otherwise both are 0.
  void Evaluate(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const override;
};

}  // namespace aprl
