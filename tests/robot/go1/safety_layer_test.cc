#include "aprl/robot/go1/safety_layer.h"

#include <gtest/gtest.h>

#include <random>

namespace aprl {
namespace {

TEST(SafetyLayerTest, CutOffKeepsThePdTorqueUnderTheLimit) {
  const Go1SafetySettings s;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-1.5, 1.5), rate(-30, 30);
  int changed_total = 0;
  for (int trial = 0; trial < 200; ++trial) {
    JointVector q, dq, target;
    for (int j = 0; j < kNumJoints; ++j) q[j] = angle(rng), dq[j] = rate(rng), target[j] = angle(rng);
    const JointVector original = target;
    changed_total += CutOffTorque(s, q, dq, target);
    for (int j = 0; j < kNumJoints; ++j) {
      const double m = s.torque_limit[j % 3] * s.power_protect_factor;
      const double torque = s.kp * (target[j] - q[j]) - std::clamp(s.kd * dq[j], -m, m);
      const bool within = std::abs(s.kp * (original[j] - q[j]) - std::clamp(s.kd * dq[j], -m, m)) <= m;
      if (within) {
        EXPECT_EQ(target[j], original[j]);  // a safe target is left alone
      } else {
        // pulled in, but never past the measured position
        EXPECT_LE(std::abs(target[j] - q[j]), std::abs(original[j] - q[j]) + 1e-12);
        EXPECT_TRUE(std::abs(torque) <= m + 1e-9 || target[j] == q[j]);
      }
    }
  }
  EXPECT_GT(changed_total, 100);
}

TEST(SafetyLayerTest, CutOffNumbersOfTheSpec) {
  // hip limit 23.7 × 0.6 = 14.22 N·m, Kp 20: at rest a step of at most 0.711 rad
  const Go1SafetySettings s;
  JointVector q = JointVector::Zero(), dq = JointVector::Zero(), target = JointVector::Constant(2.0);
  EXPECT_EQ(CutOffTorque(s, q, dq, target), 12);
  EXPECT_NEAR(target[0], 14.22 / 20, 1e-12);
  EXPECT_NEAR(target[2], 35.55 * 0.6 / 20, 1e-12);
}

TEST(SafetyLayerTest, JointLimitClampAndPower) {
  JointVector target = NominalPose();
  target[0] = 2.0;   // hip beyond 1.047
  target[5] = -3.0;  // calf beyond -2.721
  EXPECT_EQ(ClampToJointLimits(target), 2);
  EXPECT_DOUBLE_EQ(target[0], 1.047);
  EXPECT_DOUBLE_EQ(target[5], -2.721);
  JointVector torque = JointVector::Zero(), velocity = JointVector::Zero();
  torque[0] = 10, velocity[0] = -3;
  torque[4] = -2, velocity[4] = -5;
  EXPECT_DOUBLE_EQ(MechanicalPower(torque, velocity), 40.0);
}

TEST(SafetyLayerTest, ServoAndDampingCommands) {
  const Go1SafetySettings s;
  const LowCommand servo = ServoCommand(s, NominalPose());
  EXPECT_EQ(servo.motors[4].mode, go1::kModeServo);
  EXPECT_FLOAT_EQ(servo.motors[4].q, static_cast<float>(NominalPose()[4]));
  EXPECT_FLOAT_EQ(servo.motors[4].kp, 20.0f);
  EXPECT_EQ(servo.motors[12].mode, go1::kModeIdle);
  const LowCommand damping = DampingCommand(s);
  EXPECT_EQ(damping.motors[0].q, go1::kPosStop);
  EXPECT_EQ(damping.motors[0].dq, 0.0f);
  EXPECT_EQ(damping.motors[0].kp, 0.0f);
  EXPECT_FLOAT_EQ(damping.motors[0].kd, 3.0f);
  JointVector sitting = SittingPose();
  EXPECT_EQ(ClampToJointLimits(sitting), 0);
}

TEST(SafetyLayerTest, CountersByKind) {
  InterventionCounters counters;
  counters.Add(Intervention::kStateTimeout);
  counters.Add(Intervention::kTorqueCutoff, 5);
  EXPECT_EQ(counters[Intervention::kStateTimeout], 1u);
  EXPECT_EQ(counters[Intervention::kTorqueCutoff], 5u);
  EXPECT_EQ(counters[Intervention::kPowerLimit], 0u);
  EXPECT_EQ(InterventionName(Intervention::kTargetTimeout), "target_timeout");
}

}  // namespace
}  // namespace aprl
