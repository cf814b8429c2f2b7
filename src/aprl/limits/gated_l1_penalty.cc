#include "aprl/limits/gated_l1_penalty.h"

namespace aprl {

void GatedL1Penalty::Evaluate(const Eigen::MatrixXf& /*observations*/, const Eigen::MatrixXf& actions,
                              Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const {
  const Eigen::Index n = actions.cols();
  penalty.resize(n);
  gradient.resize(actions.rows(), n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto a = actions.col(j).array();
    // Strict, as coded: a sample exactly on the limit is inside.
    const bool outside = (a.abs() > soft_limit()).any();
    if (outside) {
      penalty[j] = weight() * a.abs().sum();
      gradient.col(j) = weight() * a.sign().matrix();
    } else {
      penalty[j] = 0.0f;
      gradient.col(j).setZero();
    }
  }
}

}  // namespace aprl
