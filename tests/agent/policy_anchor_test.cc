#include "aprl/agent/policy_anchor.h"

#include <gtest/gtest.h>

#include "aprl/core/random.h"

namespace aprl {
namespace {

constexpr int kObs = 5;
constexpr int kAct = 3;

Eigen::MatrixXf RandomMatrix(int rows, int cols, uint64_t seed) {
  Rng rng(seed, "anchor_test");
  Eigen::MatrixXf m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = static_cast<float>(rng.Uniform() * 1.6 - 0.8);
  return m;
}

TEST(PolicyAnchorTest, PullsTowardsTheStartPoliciesDeterministicAction) {
  Actor start(kObs, kAct, ActorSpec{.hidden = {8, 8}});
  Rng init(3, "actor");
  start.Reinitialize(init);
  const PolicyAnchor anchor(&start, 10.0f);
  const Eigen::MatrixXf obs = RandomMatrix(kObs, 6, 1);
  MlpWorkspace ws;
  const Eigen::MatrixXf at_start = start.DeterministicAction(obs, ws);
  Eigen::RowVectorXf penalty;
  Eigen::MatrixXf gradient;

  anchor.Evaluate(obs, at_start, penalty, gradient);
  EXPECT_EQ(penalty.size(), 6);
  EXPECT_EQ(penalty.maxCoeff(), 0.0f);
  EXPECT_EQ(gradient.cwiseAbs().maxCoeff(), 0.0f);

  const Eigen::MatrixXf away = at_start + RandomMatrix(kAct, 6, 2) * 0.5f;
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

}  // namespace
}  // namespace aprl
