#include "aprl/robot/go1/safety_layer.h"

#include <algorithm>
#include <cmath>

namespace aprl {

std::string InterventionName(Intervention kind) {
  switch (kind) {
    case Intervention::kTorqueCutoff:
      return "torque_cutoff";
    case Intervention::kJointLimit:
      return "joint_limit";
    case Intervention::kPowerLimit:
      return "power_limit";
    case Intervention::kTemperature:
      return "temperature";
    case Intervention::kStateTimeout:
      return "state_timeout";
    case Intervention::kStateDelay:
      return "state_delay";
    case Intervention::kTargetTimeout:
      return "target_timeout";
    case Intervention::kEmergencyStop:
      return "emergency_stop";
    case Intervention::kCount:
      break;
  }
  return "?";
}

int CutOffTorque(const Go1SafetySettings& s, const JointVector& q, const JointVector& dq,
                 JointVector& target) {
  int changed = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    const double m = s.torque_limit[j % 3] * s.power_protect_factor;
    const double d = std::clamp(s.kd * dq[j], -m, m);
    // Kp·Δq − d must lie in [−m, m]; the bounds also admit Δq = 0, so holding still is always allowed
    const double low = std::min((d - m) / s.kp, 0.0), high = std::max((d + m) / s.kp, 0.0);
    const double delta = target[j] - q[j];
    const double allowed = std::clamp(delta, low, high);
    if (allowed != delta) {
      target[j] = q[j] + allowed;
      ++changed;
    }
  }
  return changed;
}

int ClampToJointLimits(JointVector& target) {
  int clamped = 0;
  const JointVector low = JointLowerLimits(), high = JointUpperLimits();
  for (int j = 0; j < kNumJoints; ++j) {
    const double inside = std::clamp(target[j], low[j], high[j]);
    clamped += inside != target[j] ? 1 : 0;
    target[j] = inside;
  }
  return clamped;
}

double MechanicalPower(const JointVector& torque, const JointVector& velocity) {
  return (torque.array() * velocity.array()).abs().sum();
}

LowCommand ServoCommand(const Go1SafetySettings& s, const JointVector& target) {
  LowCommand command;
  for (int j = 0; j < kNumJoints; ++j) {
    command.motors[j] = {go1::kModeServo,          static_cast<float>(target[j]), 0.0f, 0.0f,
                         static_cast<float>(s.kp), static_cast<float>(s.kd)};
  }
  return command;
}

LowCommand DampingCommand(const Go1SafetySettings& s) {
  LowCommand command;
  for (int j = 0; j < kNumJoints; ++j) {
    command.motors[j] = {go1::kModeServo, go1::kPosStop, 0.0f, 0.0f, 0.0f, static_cast<float>(s.damping_kd)};
  }
  return command;
}

JointVector SittingPose() {
  JointVector pose;
  for (int leg = 0; leg < kNumLegs; ++leg) pose.segment<3>(3 * leg) << 0.0, 1.1, -2.6;  // folded legs
  return pose;
}

}  // namespace aprl
