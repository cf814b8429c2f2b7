#include "aprl/agent/sum_penalty.h"

namespace aprl {

void SumPenalty::Evaluate(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                          Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const {
  Sum([&](const ActionPenalty* p, Eigen::RowVectorXf& v,
          Eigen::MatrixXf& g) { p->Evaluate(observations, actions, v, g); },
      actions, penalty, gradient);
}

void SumPenalty::EvaluateSampled(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                                 const Eigen::MatrixXf& noise, Eigen::RowVectorXf& penalty,
                                 Eigen::MatrixXf& gradient) const {
  Sum([&](const ActionPenalty* p, Eigen::RowVectorXf& v,
          Eigen::MatrixXf& g) { p->EvaluateSampled(observations, actions, noise, v, g); },
      actions, penalty, gradient);
}

void SumPenalty::Sum(const Term& evaluate, const Eigen::MatrixXf& actions, Eigen::RowVectorXf& penalty,
                     Eigen::MatrixXf& gradient) const {
  if (a_ != nullptr && b_ != nullptr) {
    evaluate(a_, penalty, gradient);
    evaluate(b_, penalty_b_, gradient_b_);
    penalty += penalty_b_;
    gradient += gradient_b_;
  } else if (a_ != nullptr || b_ != nullptr) {
    evaluate(a_ != nullptr ? a_ : b_, penalty, gradient);
  } else {
    penalty.setZero(actions.cols());
    gradient.setZero(actions.rows(), actions.cols());
  }
}

}  // namespace aprl
