#include "aprl/limits/hinge_penalty.h"

#include <gtest/gtest.h>

namespace aprl {
namespace {

TEST(HingePenaltyTest, PenalisesOnlyTheExcessOfEachDimension) {
  const HingePenalty penalty(10.0f, 0.5f);
  Eigen::MatrixXf a(3, 2);
  a << 0.7f, 0.1f,   //
      -0.9f, -0.5f,  //
      0.2f, 0.49f;
  Eigen::RowVectorXf p;
  Eigen::MatrixXf g;
  penalty.Evaluate(Eigen::MatrixXf::Zero(4, 2), a, p, g);
  EXPECT_NEAR(p[0], 10.0f * (0.2f + 0.4f), 1e-5f);
  EXPECT_FLOAT_EQ(p[1], 0.0f);  // on or inside the limit: nothing
  Eigen::MatrixXf expected(3, 2);
  expected << 10, 0, -10, 0, 0, 0;
  EXPECT_EQ(g, expected);
}

}  // namespace
}  // namespace aprl
