#include "aprl/limits/action_limits.h"

#include <gtest/gtest.h>

#include "aprl/limits/gated_l1_penalty.h"
#include "aprl/limits/hinge_penalty.h"
#include "aprl/task/action_rescale.h"

namespace aprl {
namespace {

// The spans of the task's rescale at full action range (spec §2.2).
struct Spans {
  Eigen::VectorXf below, above;
};

Spans TaskSpans(const ActionRescale& rescale) {
  const JointVector center = NominalPose();
  return {(center - rescale.lower()).cast<float>(), (rescale.upper() - center).cast<float>()};
}

ActionLimits Make(const std::string& mode, const LimitsSettings& base = {}) {
  LimitsSettings s = base;
  s.mode = mode;
  const Spans spans = TaskSpans(ActionRescale(1.0));
  return ActionLimits(s, spans.below, spans.above);
}

TEST(ActionLimitsTest, PenaltyOnlyInSoftMode) {
  for (const std::string mode : {"hard", "box", "none"}) EXPECT_EQ(Make(mode).Penalty(0.4), nullptr) << mode;
  ActionLimits soft = Make("soft");
  const auto* hinge = dynamic_cast<const HingePenalty*>(soft.Penalty(0.45));
  ASSERT_NE(hinge, nullptr);
  EXPECT_FLOAT_EQ(hinge->soft_limit(), 0.45f);
  EXPECT_FLOAT_EQ(hinge->weight(), 10.0f);
  LimitsSettings s;
  s.penalty = "gated_l1";
  s.penalty_weight = 12;
  ActionLimits gated = Make("soft", s);
  const auto* l1 = dynamic_cast<const GatedL1Penalty*>(gated.Penalty(0.5));
  ASSERT_NE(l1, nullptr);
  EXPECT_FLOAT_EQ(l1->soft_limit(), 0.5f);
  EXPECT_FLOAT_EQ(l1->weight(), 12.0f);
  gated.Penalty(0.3);
  EXPECT_FLOAT_EQ(l1->soft_limit(), 0.3f);  // the same object, its limit moved
}

TEST(ActionLimitsTest, HardClipsAtLimitSoftAndNoneLeaveActionAlone) {
  Eigen::VectorXf a = Eigen::VectorXf::LinSpaced(kNumJoints, -1.0f, 1.0f);
  const Eigen::VectorXf hard = Make("hard").Constrain(a, 0.4);
  EXPECT_FLOAT_EQ(hard.maxCoeff(), 0.4f);
  EXPECT_FLOAT_EQ(hard.minCoeff(), -0.4f);
  for (int j = 0; j < kNumJoints; ++j) {
    if (std::abs(a[j]) <= 0.4f) {
      EXPECT_EQ(hard[j], a[j]) << j;
    }
  }
  EXPECT_EQ(Make("soft").Constrain(a, 0.4), a);
  EXPECT_EQ(Make("none").Constrain(a, 0.4), a);
}

TEST(ActionLimitsTest, BoxIsNominalPlusActionTimesRangeInJointSpace) {
  const ActionRescale rescale(1.0);
  const ActionLimits box = Make("box");
  const LimitsSettings defaults;
  // The whole policy range is the box: a reaches nominal + a · r_j after the task's rescale, on both sides.
  for (const float a : {-1.0f, -0.5f, 0.25f, 1.0f}) {
    const Eigen::VectorXf action = Eigen::VectorXf::Constant(kNumJoints, a);
    const JointVector target = rescale.ToJointTarget(box.Executed(action));
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_NEAR(target[j] - NominalPose()[j], a * defaults.restricted_range[j % 3], 1e-6) << a << " " << j;
    }
  }
  // FR hip: 0.2 rad of the 0.947 rad below and 1.147 rad above the nominal pose.
  EXPECT_NEAR(box.box_lower()[0], -0.2f / 0.947f, 1e-6f);
  EXPECT_NEAR(box.box_upper()[0], 0.2f / 1.147f, 1e-6f);
  // The stored action is the policy's own, and the limit A plays no part.
  const Eigen::VectorXf a = Eigen::VectorXf::LinSpaced(kNumJoints, -1.0f, 1.0f);
  EXPECT_EQ(box.Constrain(a, 0.01), a);
  // The other modes execute what they store.
  EXPECT_EQ(Make("hard").Executed(a), a);
  EXPECT_EQ(Make("soft").Executed(a), a);
}

TEST(ActionLimitsTest, BoxCapsAtTheActionSpace) {
  LimitsSettings s;
  s.restricted_range = {3.0, 3.0, 3.0};  // wider than every joint's range
  const ActionLimits box = Make("box", s);
  EXPECT_EQ(box.box_lower(), -Eigen::VectorXf::Ones(kNumJoints));
  EXPECT_EQ(box.box_upper(), Eigen::VectorXf::Ones(kNumJoints));
}

TEST(ActionLimitsTest, RandomActionsStayInRangeAndEnlargeFifteenPercentOfTheTime) {
  constexpr int kDraws = 20000;
  constexpr double kLimit = 0.3;
  for (const std::string mode : {"soft", "hard"}) {
    const ActionLimits limits = Make(mode);
    Rng rng(5, "test");
    int beyond = 0;
    float largest = 0;
    for (int i = 0; i < kDraws; ++i) {
      const float m = limits.RandomAction(kLimit, 0.15, rng).cwiseAbs().maxCoeff();
      largest = std::max(largest, m);
      beyond += m > kLimit;
    }
    EXPECT_LE(largest, 1.5 * kLimit) << mode;
    EXPECT_GT(largest, 1.45 * kLimit) << mode;
    // An enlarged draw (±0.45) leaves ±0.3 unless all 12 values fall inside: 0.15 · (1 − (2/3)^12).
    const double expected = 0.15 * (1.0 - std::pow(2.0 / 3.0, 12));
    EXPECT_NEAR(static_cast<double>(beyond) / kDraws, expected, 0.01) << mode;
  }
  // 1.5 A is capped at 1.
  Rng rng(6, "test");
  for (int i = 0; i < 2000; ++i)
    EXPECT_LE(Make("soft").RandomAction(0.9, 1.0, rng).cwiseAbs().maxCoeff(), 1.0f);
  // Without enlargement the draws stay within ±A.
  for (int i = 0; i < 2000; ++i)
    EXPECT_LE(Make("soft").RandomAction(0.2, 0.0, rng).cwiseAbs().maxCoeff(), 0.2f);
}

TEST(ActionLimitsTest, RandomActionsOfBoxAndNoneSpanTheirWholeActionSpace) {
  for (const std::string mode : {"box", "none"}) {
    const ActionLimits limits = Make(mode);
    Rng rng(7, "test");
    float largest = 0;
    for (int i = 0; i < 5000; ++i) {
      const Eigen::VectorXf a = limits.RandomAction(0.3, 0.15, rng);
      ASSERT_EQ(a.size(), kNumJoints);
      EXPECT_LE(a.cwiseAbs().maxCoeff(), 1.0f) << mode;
      largest = std::max(largest, a.cwiseAbs().maxCoeff());
    }
    EXPECT_GT(largest, 0.99f) << mode;  // the limit A does not apply
  }
}

TEST(ActionLimitsTest, FractionOutsideCountsEntriesBeyondLimit) {
  Eigen::MatrixXf a(2, 3);
  a << 0.1f, -0.6f, 0.5f,  //
      0.7f, 0.2f, -0.5f;
  EXPECT_DOUBLE_EQ(ActionLimits::FractionOutside(a, 0.5), 2.0 / 6.0);  // 0.5 itself is inside
  EXPECT_DOUBLE_EQ(ActionLimits::FractionOutside(Eigen::MatrixXf(12, 0), 0.5), 0.0);
}

TEST(ActionLimitsTest, RejectsUnknownModeAndBadSpans) {
  const Spans spans = TaskSpans(ActionRescale(1.0));
  LimitsSettings s;
  s.mode = "clip";
  EXPECT_THROW(ActionLimits(s, spans.below, spans.above), std::invalid_argument);
  s.mode = "soft";
  s.penalty = "l2";
  EXPECT_THROW(ActionLimits(s, spans.below, spans.above), std::invalid_argument);
  s.penalty = "hinge";
  EXPECT_THROW(ActionLimits(s, spans.below, spans.above.head(3)), std::invalid_argument);
  EXPECT_THROW(ActionLimits(s, spans.below, Eigen::VectorXf::Zero(kNumJoints)), std::invalid_argument);
}

}  // namespace
}  // namespace aprl
