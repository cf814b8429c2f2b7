#include "aprl/limits/hinge_penalty.h"

namespace aprl {

void HingePenalty::Evaluate(const Eigen::MatrixXf& /*observations*/, const Eigen::MatrixXf& actions,
                            Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const {
  const auto outside = actions.array().abs() > soft_limit();
  penalty = weight() * (actions.array().abs() - soft_limit()).max(0.0f).colwise().sum();
  gradient = outside.select(weight() * actions.array().sign(), 0.0f).matrix();
}

}  // namespace aprl
