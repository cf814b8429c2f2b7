#include "aprl/limits/hinge_penalty.h"

namespace aprl {

void HingePenalty::Evaluate(const Eigen::MatrixXf& /*observations*/, const Eigen::MatrixXf& actions,
                            Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const {
  const auto outside = actions.array().abs() > soft_limit_;
  penalty = weight_ * (actions.array().abs() - soft_limit_).max(0.0f).colwise().sum();
  gradient = outside.select(weight_ * actions.array().sign(), 0.0f).matrix();
}

}  // namespace aprl
