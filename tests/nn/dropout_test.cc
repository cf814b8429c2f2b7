#include "aprl/nn/dropout.h"

#include <gtest/gtest.h>

#include "aprl/nn/relu.h"

namespace aprl {
namespace {

TEST(DropoutTest, DropsTheRightShareAndPreservesTheMean) {
  const Dropout dropout(0.01f);
  Rng rng(3);
  Eigen::MatrixXf x = Eigen::MatrixXf::Ones(256, 1000);
  DropoutMask mask;
  dropout.Forward(x, mask, rng);
  const double dropped = (x.array() == 0.0f).cast<double>().mean();
  EXPECT_NEAR(dropped, 0.01, 0.0006);  // 256 000 Bernoulli(0.01): σ ≈ 0.0002
  EXPECT_EQ(static_cast<Eigen::Index>(mask.dropped.size()), (x.array() == 0.0f).count());
  EXPECT_NEAR(x.mean(), 1.0, 0.001);
  EXPECT_FLOAT_EQ(x.maxCoeff(), 1.0f / 0.99f);
}

TEST(DropoutTest, PositionsAreIndependentOfEachOther) {
  // Geometric skipping must give i.i.d. decisions: pairs of neighbours are both dropped at rate p².
  const Dropout dropout(0.2f);
  Rng rng(4);
  Eigen::MatrixXf x = Eigen::MatrixXf::Ones(1000, 500);
  DropoutMask mask;
  dropout.Forward(x, mask, rng);
  const Eigen::ArrayXXf d = (x.array() == 0.0f).cast<float>();
  const double both = (d.topRows(999) * d.bottomRows(999)).mean();
  EXPECT_NEAR(both, 0.04, 0.002);
  EXPECT_NEAR(d.mean(), 0.2, 0.002);
}

TEST(DropoutTest, BackwardAppliesTheSameMask) {
  // y = x ⊙ m is linear in x, so d(Σ c ⊙ y)/dx = c ⊙ m exactly.
  const Dropout dropout(0.3f);
  Rng rng(4);
  Eigen::MatrixXf x = Eigen::MatrixXf::Ones(7, 9);
  DropoutMask mask;
  dropout.Forward(x, mask, rng);
  const Eigen::MatrixXf m = x;  // the mask itself
  ASSERT_GT((m.array() == 0).count(), 0);
  Eigen::MatrixXf c = Eigen::MatrixXf::Random(7, 9);
  const Eigen::MatrixXf expected = c.cwiseProduct(m);
  dropout.Backward(c, mask);
  EXPECT_TRUE(c.isApprox(expected));
}

TEST(DropoutTest, SameGeneratorStateGivesSameMask) {
  const Dropout dropout(0.01f);
  Rng a(9), b(9);
  Eigen::MatrixXf x1 = Eigen::MatrixXf::Ones(33, 70), x2 = x1;
  DropoutMask m1, m2;
  dropout.Forward(x1, m1, a);
  dropout.Forward(x2, m2, b);
  EXPECT_EQ(m1.dropped, m2.dropped);
  EXPECT_EQ(x1, x2);
}

TEST(DropoutTest, RejectsRatesOutsideTheOpenUnitInterval) {
  EXPECT_THROW(Dropout(0.0f), std::invalid_argument);
  EXPECT_THROW(Dropout(1.0f), std::invalid_argument);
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
