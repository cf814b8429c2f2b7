#include "aprl/task/action_filter.h"

#include <gtest/gtest.h>

namespace aprl {
namespace {

TEST(ActionFilterTest, ButterworthCoefficientsAt8HzOf20Hz) {
  const FilterCoefficients c = DesignButterworthLowPass(8.0, 20.0);
  // scipy.signal.butter(2, 0.8) to the last digits.
  EXPECT_NEAR(c.b[0], 0.6389455251590224, 1e-15);
  EXPECT_NEAR(c.b[1], 1.2778910503180447, 1e-15);
  EXPECT_NEAR(c.b[2], 0.6389455251590224, 1e-15);
  EXPECT_DOUBLE_EQ(c.a[0], 1.0);
  EXPECT_NEAR(c.a[1], 1.142980502539901, 1e-15);
  EXPECT_NEAR(c.a[2], 0.41280159809618855, 1e-15);
}

TEST(ActionFilterTest, DcGainIsOne) {
  for (double cutoff : {0.5, 2.0, 8.0, 9.5}) {
    const FilterCoefficients c = DesignButterworthLowPass(cutoff, 20.0);
    EXPECT_NEAR((c.b[0] + c.b[1] + c.b[2]) / (c.a[0] + c.a[1] + c.a[2]), 1.0, 1e-12) << cutoff;
  }
  // A constant input converges to itself from any start.
  ActionFilter filter(8.0, 20.0);
  filter.Reset(JointVector::Zero());
  const JointVector x = JointVector::Constant(0.7);
  JointVector y;
  for (int i = 0; i < 200; ++i) y = filter.Filter(x);
  EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ActionFilterTest, FirstOutputBlendsInputWithResetValue) {
  ActionFilter filter(8.0, 20.0);
  const JointVector nominal = NominalPose();
  filter.Reset(nominal);
  JointVector x;
  for (int j = 0; j < kNumJoints; ++j) x[j] = 0.1 * j - 0.5;
  const JointVector y = filter.Filter(x);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(y[j], 0.63894553 * x[j] + 0.36105447 * nominal[j], 1e-7);  // the spec's rounded weights
    EXPECT_NEAR(y[j], 0.6389455251590224 * x[j] + (1 - 0.6389455251590224) * nominal[j], 1e-15);
  }
}

TEST(ActionFilterTest, ResetValueHeldPassesUnchanged) {
  ActionFilter filter(8.0, 20.0);
  filter.Reset(NominalPose());
  for (int i = 0; i < 5; ++i)
    EXPECT_LT((filter.Filter(NominalPose()) - NominalPose()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(ActionFilterTest, ZeroCutoffPassesThrough) {
  ActionFilter filter(0.0, 20.0);
  EXPECT_FALSE(filter.enabled());
  filter.Reset(NominalPose());
  const JointVector x = JointVector::Constant(-0.3);
  EXPECT_EQ(filter.Filter(x), x);
  EXPECT_EQ(filter.Filter(-x), -x);
}

TEST(ActionFilterTest, RejectsCutoffAtOrAboveNyquist) {
  EXPECT_THROW(DesignButterworthLowPass(10.0, 20.0), std::invalid_argument);
  EXPECT_THROW(DesignButterworthLowPass(-1.0, 20.0), std::invalid_argument);
}

}  // namespace
}  // namespace aprl
