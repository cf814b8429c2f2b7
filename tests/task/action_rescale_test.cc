#include "aprl/task/action_rescale.h"

#include <gtest/gtest.h>

namespace aprl {
namespace {

Eigen::VectorXf Constant(float a) { return Eigen::VectorXf::Constant(kNumJoints, a); }

void ExpectNear(const JointVector& a, const JointVector& b, double tol = 1e-12) {
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), tol) << a.transpose() << "\n vs " << b.transpose();
}

TEST(ActionRescaleTest, ZeroIsNominalPoseAndOnesAreLimits) {
  const ActionRescale rescale(1.0);
  ExpectNear(rescale.ToJointTarget(Constant(0.0f)), NominalPose());
  ExpectNear(rescale.ToJointTarget(Constant(1.0f)), JointUpperLimits());
  ExpectNear(rescale.ToJointTarget(Constant(-1.0f)), JointLowerLimits());
}

TEST(ActionRescaleTest, SidesHaveTheirOwnSpan) {
  const ActionRescale rescale(1.0);
  const JointVector up = rescale.ToJointTarget(Constant(0.5f));
  const JointVector down = rescale.ToJointTarget(Constant(-0.5f));
  // FR thigh: nominal 0.5853982, span above 2.3806018, below 1.2483982 (spec §2.2).
  EXPECT_NEAR(up[1], 0.5853981633974483 + 0.5 * 2.3806018366025517, 1e-12);
  EXPECT_NEAR(down[1], 0.5853981633974483 - 0.5 * 1.2483981633974483, 1e-12);
}

TEST(ActionRescaleTest, ActionsOutsideUnitRangeAreClipped) {
  const ActionRescale rescale(1.0);
  ExpectNear(rescale.ToJointTarget(Constant(3.0f)), JointUpperLimits());
  ExpectNear(rescale.ToJointTarget(Constant(-7.0f)), JointLowerLimits());
}

TEST(ActionRescaleTest, HalfRangeHalvesSpans) {
  const ActionRescale rescale(0.5);
  const JointVector nominal = NominalPose();
  ExpectNear(rescale.ToJointTarget(Constant(0.0f)), nominal);
  ExpectNear(rescale.ToJointTarget(Constant(1.0f)) - nominal, 0.5 * (JointUpperLimits() - nominal));
  ExpectNear(rescale.ToJointTarget(Constant(-1.0f)) - nominal, 0.5 * (JointLowerLimits() - nominal));
  ExpectNear(rescale.upper(), nominal + 0.5 * (JointUpperLimits() - nominal));
}

TEST(ActionRescaleTest, RejectsWrongSize) {
  const ActionRescale rescale(1.0);
  EXPECT_THROW(rescale.ToJointTarget(Eigen::VectorXf::Zero(11)), std::invalid_argument);
}

}  // namespace
}  // namespace aprl
