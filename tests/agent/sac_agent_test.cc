#include "aprl/agent/sac_agent.h"

#include <gtest/gtest.h>

#include <string>

#include "aprl/agent/agent.h"
#include "testing/gradient_check.h"

namespace aprl {
namespace {

using testing::RandomMatrix;

constexpr int kObs = 4, kAct = 3, kBatch = 32;
constexpr float kLimit = 0.3f;

AgentSettings SmallSettings(const std::string& algorithm) {
  AgentSettings s;
  s.algorithm = algorithm;
  for (LearnerSettings* learner : {&s.droq.common, &s.crossq.common}) {
    learner->batch_size = kBatch;
    learner->actor_hidden = {16, 16};
    learner->critic_hidden = {16, 16};
  }
  s.dynamics_hidden = {8};
  s.threads = 1;
  return s;
}

// The soft limit's hinge σ Σ max(0, |a| − A) with σ = 10 (limits/ is above agent/, so written here).
class Hinge : public ActionPenalty {
 public:
  void Evaluate(const Eigen::MatrixXf&, const Eigen::MatrixXf& a, Eigen::RowVectorXf& penalty,
                Eigen::MatrixXf& gradient) const override {
    const Eigen::ArrayXXf outside = (a.array().abs() > kLimit).cast<float>();
    penalty = 10.0f * ((a.array().abs() - kLimit).max(0.0f)).colwise().sum();
    gradient = (10.0f * outside * a.array().sign()).matrix();
  }
};

float Sum(const ParameterList& parameters) {
  float sum = 0;
  for (const Parameter* p : parameters) sum += p->value.sum();
  return sum;
}

class FitActorToPenaltyTest : public ::testing::TestWithParam<std::string> {};

TEST_P(FitActorToPenaltyTest, TheFreshPolicyEndsInsideTheLimitWithoutTouchingCriticsOrTemperature) {
  std::unique_ptr<Agent> agent = MakeAgent(kObs, kAct, SmallSettings(GetParam()), 5);
  const AgentLayout layout = agent->Layout();
  const float critics_before = Sum(layout.networks[1].tensors);
  const float temperature_before = Sum(layout.networks.back().tensors);
  const Hinge hinge;

  const float first = agent->FitActorToPenalty(RandomMatrix(kObs, kBatch, 1), hinge);
  float last = first;
  for (int k = 0; k < 1000; ++k) last = agent->FitActorToPenalty(RandomMatrix(kObs, kBatch, 2 + k), hinge);

  EXPECT_GT(first, 1.0f);  // as initialised, the samples reach far outside ±0.3
  EXPECT_LT(last, 0.05f * first);
  // Acting afterwards: most sampled actions inside the limit, and not collapsed onto one point.
  Eigen::MatrixXf actions(kAct, 200);
  for (int j = 0; j < actions.cols(); ++j) actions.col(j) = agent->SampleAction(RandomMatrix(kObs, 1, 500 + j));
  EXPECT_LT((actions.array().abs() > kLimit).cast<float>().mean(), 0.1f);
  const Eigen::VectorXf mean = actions.rowwise().mean();
  EXPECT_GT((actions.colwise() - mean).array().abs().mean(), 0.02f);
  EXPECT_EQ(Sum(layout.networks[1].tensors), critics_before);
  EXPECT_EQ(Sum(layout.networks.back().tensors), temperature_before);
}

INSTANTIATE_TEST_SUITE_P(BothLearners, FitActorToPenaltyTest, ::testing::Values("droq", "crossq"));

}  // namespace
}  // namespace aprl
