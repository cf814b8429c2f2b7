#include "aprl/agent/policy_anchor.h"

namespace aprl {

void PolicyAnchor::Evaluate(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                            Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const {
  gradient = actions - start_->DeterministicAction(observations, workspace_);
  penalty = weight_ * gradient.colwise().squaredNorm();
  gradient *= 2 * weight_;
}

}  // namespace aprl
