// The safety behaviour of the paper's real system, applied by the driver to every 2 ms command
// (spec/go1_low_level_protocol.md, "Safety behaviour"): the torque cut-off folded into the PD target, the
// joint-limit clamp, a total mechanical power limit, the temperature stop, and the damping command that a
// watchdog or an emergency stop falls back to.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "aprl/robot/go1/low_command.h"
#include "aprl/robot/go1_constants.h"

namespace aprl {

struct Go1SafetySettings {
  double kp = 20.0;  // PD gains sent to the motor board
  double kd = 1.0;
  double power_protect_factor = 0.6;                          // torque limit = actuator limit × this
  std::array<double, 3> torque_limit = kActuatorTorqueLimit;  // hip, thigh, calf, N·m
  double max_power = 500.0;       // W of Σ|τ·q̇| over the joints (our choice); above: damping
  double power_window = 0.1;      // s: the power is averaged (exponentially) over this before the check
  double max_temperature = 60.0;  // °C; above: sit down, then wait for the operator
  double state_timeout = 0.020;   // s without a valid state: damping
  // s of added delay of the newest state (its age from the robot's tick, over the least delayed state's);
  // above: damping
  double max_state_delay = 0.050;
  double target_timeout = 0.200;  // s without a new policy target: damping
  double damping_kd = 3.0;        // N·m·s/rad of the damping command
  double sit_seconds = 2.0;       // time to move to the sitting pose
  double rest_timeout = 10.0;     // s the program's exit waits, damping, for the robot to be still
};

// What made the safety layer step in; each kind has its counter.
enum class Intervention {
  kTorqueCutoff,   // a target was pulled in so the PD torque stays under the limit
  kJointLimit,     // a target was clamped to the joint range
  kPowerLimit,     // the mechanical power exceeded max_power
  kTemperature,    // a joint passed max_temperature
  kStateTimeout,   // no valid state for state_timeout
  kStateDelay,     // the newest state arrived more than max_state_delay later than the link's usual
  kTargetTimeout,  // no new target for target_timeout
  kEmergencyStop,  // the remote's emergency-stop combination
  kCount
};
std::string InterventionName(Intervention kind);

struct InterventionCounters {
  std::array<uint64_t, static_cast<size_t>(Intervention::kCount)> count{};

  void Add(Intervention kind, uint64_t n = 1) { count[static_cast<size_t>(kind)] += n; }
  uint64_t operator[](Intervention kind) const { return count[static_cast<size_t>(kind)]; }
};

// Moves each target towards the measured position just enough that |Kp(target − q) − Kd·q̇| ≤ the torque
// limit; returns how many joints were changed.
int CutOffTorque(const Go1SafetySettings& s, const JointVector& q, const JointVector& dq,
                 JointVector& target);
// Clamps every target to the Go1's joint range; returns how many were clamped.
int ClampToJointLimits(JointVector& target);
// Σ|τ·q̇| over the joints, W.
double MechanicalPower(const JointVector& torque, const JointVector& velocity);
// The servo command holding `target` with the settings' gains (motors 12..19 stay idle).
LowCommand ServoCommand(const Go1SafetySettings& s, const JointVector& target);
// Damping: no position loop (q = PosStop), dq = 0, Kp = 0, Kd = damping_kd.
LowCommand DampingCommand(const Go1SafetySettings& s);
// The pose the robot sits down in when a joint is too hot.
JointVector SittingPose();

}  // namespace aprl
