#include "aprl/task/action_pipeline.h"

#include <gtest/gtest.h>

namespace aprl {
namespace {

Eigen::VectorXf Constant(float a) { return Eigen::VectorXf::Constant(kNumJoints, a); }

void ExpectNear(const JointVector& a, const JointVector& b, double tol = 1e-12) {
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), tol) << a.transpose() << "\n vs " << b.transpose();
}

TEST(ActionPipelineTest, ZeroActionCommandsNominalPoseExactly) {
  ActionPipeline pipeline(1.0, 8.0, 0.05);
  pipeline.Reset();
  for (int i = 0; i < 3; ++i) {
    const JointCommand command = pipeline.Apply(Constant(0.0f));
    ExpectNear(command.commanded, NominalPose(), 0.0);
    ExpectNear(command.target, NominalPose(), 1e-14);
  }
}

TEST(ActionPipelineTest, FilterOvershootIsClippedToTheRange) {
  ActionPipeline pipeline(1.0, 8.0, 0.05);
  pipeline.Reset();
  // A full step from the lower to the upper limits overshoots (complex poles); the clip must catch it.
  ActionFilter unclipped(8.0, 20.0);
  unclipped.Reset(NominalPose());
  bool overshoot = false;
  for (int i = 0; i < 30; ++i) {
    const float a = i < 15 ? -1.0f : 1.0f;
    const JointVector raw =
        unclipped.Filter(pipeline.rescale().ToJointTarget(Eigen::VectorXf::Constant(12, a)));
    const JointCommand command = pipeline.Apply(Constant(a));
    EXPECT_TRUE((command.target.array() <= JointUpperLimits().array()).all());
    EXPECT_TRUE((command.target.array() >= JointLowerLimits().array()).all());
    EXPECT_EQ(command.target, raw.cwiseMin(JointUpperLimits()).cwiseMax(JointLowerLimits()));
    overshoot |= (raw.array() > JointUpperLimits().array()).any();
  }
  EXPECT_TRUE(overshoot);
}

TEST(ActionPipelineTest, NoFilterGivesRescaledAction) {
  ActionPipeline pipeline(1.0, 0.0, 0.05);
  pipeline.Reset();
  ExpectNear(pipeline.Apply(Constant(1.0f)).target, JointUpperLimits());
}

}  // namespace
}  // namespace aprl
