#include "aprl/agent/policy_anchor.h"

namespace aprl {

void PolicyAnchor::Evaluate(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                            Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const {
  Pull(actions, start_->DeterministicAction(observations, workspace_), penalty, gradient);
}

void PolicyAnchor::EvaluateSampled(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                                   const Eigen::MatrixXf& noise, Eigen::RowVectorXf& penalty,
                                   Eigen::MatrixXf& gradient) const {
  sample_.noise = noise;
  start_->Sample(observations, workspace_, sample_, NormMode::kEval);
  Pull(actions, sample_.action, penalty, gradient);
}

void PolicyAnchor::Pull(const Eigen::MatrixXf& actions, const Eigen::MatrixXf& start,
                        Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const {
  gradient = actions - start;
  penalty = weight_ * gradient.colwise().squaredNorm();
  gradient *= 2 * weight_;
}

}  // namespace aprl
