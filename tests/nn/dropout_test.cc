#include "aprl/nn/dropout.h"

#include <gtest/gtest.h>

#include "aprl/nn/relu.h"

namespace aprl {
namespace {

TEST(DropoutTest, KeepsAboutTheRightShareAndPreservesTheMean) {
  const Dropout dropout(0.01f);
  EXPECT_NEAR(dropout.rate(), 0.01f, 1.0f / 65536);
  Rng rng(3);
  Eigen::MatrixXf x = Eigen::MatrixXf::Ones(256, 1000);
  Eigen::MatrixXf mask;
  dropout.Forward(x, mask, rng);
  const double dropped = (x.array() == 0.0f).cast<double>().mean();
  EXPECT_NEAR(dropped, 0.01, 0.001);
  EXPECT_NEAR(x.mean(), 1.0, 0.001);
  EXPECT_FLOAT_EQ(x.maxCoeff(), 1.0f / (1.0f - dropout.rate()));
}

TEST(DropoutTest, BackwardAppliesTheSameMask) {
  // y = x ⊙ m is linear in x, so d(Σ c ⊙ y)/dx = c ⊙ m exactly.
  const Dropout dropout(0.3f);
  Rng rng(4);
  Eigen::MatrixXf x = Eigen::MatrixXf::Random(7, 9);
  const Eigen::MatrixXf original = x;
  Eigen::MatrixXf mask;
  dropout.Forward(x, mask, rng);
  EXPECT_TRUE(x.isApprox(original.cwiseProduct(mask)));
  Eigen::MatrixXf c = Eigen::MatrixXf::Random(7, 9);
  const Eigen::MatrixXf expected = c.cwiseProduct(mask);
  Dropout::Backward(c, mask);
  EXPECT_EQ(c, expected);
  EXPECT_GT((mask.array() == 0).count(), 0);
}

TEST(DropoutTest, SameGeneratorStateGivesSameMask) {
  const Dropout dropout(0.01f);
  Rng a(9), b(9);
  Eigen::MatrixXf x1 = Eigen::MatrixXf::Ones(33, 7), x2 = x1, m1, m2;  // odd size: the tail path too
  dropout.Forward(x1, m1, a);
  dropout.Forward(x2, m2, b);
  EXPECT_EQ(m1, m2);
}

TEST(ReluTest, ForwardAndBackward) {
  Eigen::MatrixXf x(2, 2);
  x << -1, 2, 0.5, -3;
  ReluForward(x);
  Eigen::MatrixXf expected(2, 2);
  expected << 0, 2, 0.5, 0;
  EXPECT_EQ(x, expected);
  Eigen::MatrixXf d = Eigen::MatrixXf::Constant(2, 2, 5.0f);
  ReluBackward(x, d);
  expected << 0, 5, 5, 0;
  EXPECT_EQ(d, expected);
}

}  // namespace
}  // namespace aprl
