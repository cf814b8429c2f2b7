#include "aprl/agent/policy_anchor.h"

#include <gtest/gtest.h>

#include "aprl/agent/sum_penalty.h"
#include "aprl/core/random.h"
#include "testing/gradient_check.h"

namespace aprl {
namespace {

using testing::RandomMatrix;

constexpr int kObs = 5;
constexpr int kAct = 3;

// The start policy: a small actor with fixed weights.
class PolicyAnchorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Rng init(3, "actor");
    start.Reinitialize(init);
  }
  Actor start{kObs, kAct, ActorSpec{.hidden = {8, 8}}};
  MlpWorkspace ws;
};

TEST_F(PolicyAnchorTest, PullsTowardsTheStartPoliciesDeterministicAction) {
  const PolicyAnchor anchor(&start, 10.0f);
  const Eigen::MatrixXf obs = RandomMatrix(kObs, 6, 1, 0.8f);
  const Eigen::MatrixXf at_start = start.DeterministicAction(obs, ws);
  Eigen::RowVectorXf penalty;
  Eigen::MatrixXf gradient;

  anchor.Evaluate(obs, at_start, penalty, gradient);
  EXPECT_EQ(penalty.size(), 6);
  EXPECT_EQ(penalty.maxCoeff(), 0.0f);
  EXPECT_EQ(gradient.cwiseAbs().maxCoeff(), 0.0f);

  const Eigen::MatrixXf away = at_start + RandomMatrix(kAct, 6, 2, 0.4f);
  anchor.Evaluate(obs, away, penalty, gradient);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(penalty[j], 10.0f * (away.col(j) - at_start.col(j)).squaredNorm(), 1e-5f);
    // dP/da by central differences along every action dimension.
    for (int i = 0; i < kAct; ++i) {
      Eigen::MatrixXf plus = away, minus = away;
      plus(i, j) += 1e-2f;
      minus(i, j) -= 1e-2f;
      Eigen::RowVectorXf p_plus, p_minus;
      Eigen::MatrixXf unused;
      anchor.Evaluate(obs, plus, p_plus, unused);
      anchor.Evaluate(obs, minus, p_minus, unused);
      EXPECT_NEAR(gradient(i, j), (p_plus[j] - p_minus[j]) / 2e-2f, 2e-3f);
    }
  }
}

TEST_F(PolicyAnchorTest, WithTheNoiseItPullsTowardsTheStartPoliciesSampleUnderThatNoise) {
  const PolicyAnchor anchor(&start, 3.0f);
  const Eigen::MatrixXf obs = RandomMatrix(kObs, 5, 7, 0.8f);
  TanhGaussianSample sample;
  sample.noise = RandomMatrix(kAct, 5, 8, 1.6f);
  start.Sample(obs, ws, sample);
  Eigen::RowVectorXf penalty;
  Eigen::MatrixXf gradient;

  anchor.EvaluateSampled(obs, sample.action, sample.noise, penalty, gradient);
  EXPECT_EQ(penalty.maxCoeff(), 0.0f);  // the start policy's own samples are not pulled
  EXPECT_EQ(gradient.cwiseAbs().maxCoeff(), 0.0f);
  const Eigen::MatrixXf deterministic = start.DeterministicAction(obs, ws);
  anchor.EvaluateSampled(obs, deterministic, sample.noise, penalty, gradient);
  for (int j = 0; j < 5; ++j) {
    const Eigen::VectorXf d = deterministic.col(j) - sample.action.col(j);
    EXPECT_NEAR(penalty[j], 3.0f * d.squaredNorm(), 1e-5f);
    EXPECT_TRUE(gradient.col(j).isApprox(6.0f * d, 1e-5f));
  }
  // Beside the soft limit's penalty (the trainer's SumPenalty), the noise reaches the anchor too.
  const SumPenalty sum(nullptr, &anchor);
  Eigen::RowVectorXf summed;
  Eigen::MatrixXf summed_gradient;
  sum.EvaluateSampled(obs, deterministic, sample.noise, summed, summed_gradient);
  EXPECT_EQ(summed, penalty);
  EXPECT_EQ(summed_gradient, gradient);
}

}  // namespace
}  // namespace aprl
