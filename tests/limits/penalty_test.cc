// Values and gradients of the soft-limit penalties: the paper's hinge and the released code's gated L1.
#include <gtest/gtest.h>

#include "aprl/limits/gated_l1_penalty.h"
#include "aprl/limits/hinge_penalty.h"
#include "testing/gradient_check.h"

namespace aprl {
namespace {

// Columns chosen away from every kink (|aᵢ| = A, aᵢ = 0) and, for the gate, from max |aᵢ| = A.
Eigen::MatrixXf SmoothPoints() {
  Eigen::MatrixXf a(4, 3);
  a << 0.7f, 0.1f, -0.2f,   //
      -0.9f, -0.3f, 0.15f,  //
      0.2f, 0.25f, -0.95f,  //
      -0.05f, 0.35f, 0.3f;
  return a;
}

double PenaltySum(const ActionPenalty& penalty, const Eigen::MatrixXf& a) {
  Eigen::RowVectorXf p;
  Eigen::MatrixXf g;
  penalty.Evaluate(Eigen::MatrixXf::Zero(2, a.cols()), a, p, g);
  return p.cast<double>().sum();
}

void ExpectGradientMatchesFiniteDifferences(const ActionPenalty& penalty) {
  Eigen::MatrixXf a = SmoothPoints();
  Eigen::RowVectorXf p;
  Eigen::MatrixXf g;
  penalty.Evaluate(Eigen::MatrixXf::Zero(2, a.cols()), a, p, g);
  testing::GradientCheckOptions options;
  options.step = 1e-3;
  options.max_entries = 100;
  testing::ExpectGradientMatches(
      a, g, [&] { return PenaltySum(penalty, a); }, "penalty", options);
}

TEST(HingePenaltyTest, IsASoftLimitPenaltyWhoseLimitCanBeSet) {
  HingePenalty penalty(10.0f, 0.9f);
  SoftLimitPenalty& base = penalty;
  base.set_soft_limit(0.4f);
  EXPECT_FLOAT_EQ(penalty.soft_limit(), 0.4f);
  // Column 0: excesses 0.3, 0.5 → 10·0.8.
  Eigen::RowVectorXf p;
  Eigen::MatrixXf g;
  penalty.Evaluate(Eigen::MatrixXf::Zero(2, 3), SmoothPoints(), p, g);
  EXPECT_NEAR(p[0], 8.0f, 1e-5f);
  EXPECT_FLOAT_EQ(p[1], 0.0f);
  EXPECT_NEAR(p[2], 10.0f * 0.55f, 1e-5f);
}

TEST(HingePenaltyTest, GradientMatchesFiniteDifferences) {
  ExpectGradientMatchesFiniteDifferences(HingePenalty(10.0f, 0.4f));
}

TEST(GatedL1PenaltyTest, WholeL1NormOnlyWhenAnyDimensionViolates) {
  const GatedL1Penalty penalty(12.0f, 0.4f);
  Eigen::RowVectorXf p;
  Eigen::MatrixXf g;
  const Eigen::MatrixXf a = SmoothPoints();
  penalty.Evaluate(Eigen::MatrixXf::Zero(2, 3), a, p, g);
  EXPECT_NEAR(p[0], 12.0f * (0.7f + 0.9f + 0.2f + 0.05f), 1e-4f);
  EXPECT_FLOAT_EQ(p[1], 0.0f);  // every |aᵢ| ≤ 0.4
  EXPECT_NEAR(p[2], 12.0f * (0.2f + 0.15f + 0.95f + 0.3f), 1e-4f);
  // σ·sign(aᵢ) on every dimension of a violating sample, nothing elsewhere.
  Eigen::MatrixXf expected(4, 3);
  expected << 12, 0, -12,  //
      -12, 0, 12,          //
      12, 0, -12,          //
      -12, 0, 12;
  EXPECT_EQ(g, expected);
}

TEST(GatedL1PenaltyTest, OnTheLimitIsInside) {
  GatedL1Penalty penalty(12.0f, 0.5f);
  Eigen::MatrixXf a(2, 2);
  a << 0.5f, 0.5f,  //
      -0.5f, 0.51f;
  Eigen::RowVectorXf p;
  Eigen::MatrixXf g;
  penalty.Evaluate(Eigen::MatrixXf::Zero(1, 2), a, p, g);
  EXPECT_FLOAT_EQ(p[0], 0.0f);
  EXPECT_NEAR(p[1], 12.0f * 1.01f, 1e-4f);
  // The jump at the gate is at least σ·A.
  EXPECT_GE(p[1], 12.0f * 0.5f);
  penalty.set_soft_limit(0.6f);
  penalty.Evaluate(Eigen::MatrixXf::Zero(1, 2), a, p, g);
  EXPECT_FLOAT_EQ(p[1], 0.0f);
}

TEST(GatedL1PenaltyTest, GradientMatchesFiniteDifferences) {
  ExpectGradientMatchesFiniteDifferences(GatedL1Penalty(12.0f, 0.4f));
}

}  // namespace
}  // namespace aprl
