// Facts of the Unitree Go1 shared by the simulated and the real robot: joint order, limits, nominal pose.
// Values from spec/reference_behaviour.md §1.2-§1.7 (identical to Unitree's go1_const.h).
#pragma once

#include <array>
#include <string_view>

#include <Eigen/Core>

namespace aprl {

inline constexpr int kNumLegs = 4;
inline constexpr int kNumJoints = 12;

using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

// Joint index j = 3 * leg + k, legs FR, FL, RR, RL and k = hip (abduction), thigh (hip pitch), calf (knee).
inline constexpr std::array<std::string_view, kNumLegs> kLegNames = {"FR", "FL", "RR", "RL"};
inline constexpr std::array<std::string_view, 3> kJointTypeNames = {"hip", "thigh", "calf"};

// Per joint type (hip, thigh, calf).
inline constexpr std::array<double, 3> kJointMin = {-1.047, -0.663, -2.721};  // rad
inline constexpr std::array<double, 3> kJointMax = {1.047, 2.966, -0.837};    // rad
inline constexpr std::array<double, 3> kActuatorTorqueLimit = {23.7, 23.7, 35.55};  // N·m

// Standing pose the actions are centred on: [0, 45°, -90°] per leg plus the released code's shift.
inline constexpr std::array<double, kNumJoints> kNominalPose = {
    -0.1, 0.5853981633974483, -1.5707963267948966,  // FR
    0.1,  0.5853981633974483, -1.5707963267948966,  // FL
    -0.1, 0.7853981633974483, -1.5707963267948966,  // RR
    0.1,  0.7853981633974483, -1.5707963267948966,  // RL
};

// Total mass of the model (spec §1.4), kg.
inline constexpr double kGo1TotalMass = 11.985904;

// Joint-wise vectors of the arrays above.
JointVector NominalPose();
JointVector JointLowerLimits();
JointVector JointUpperLimits();
// "FR_hip", ..., "RL_calf": the joint and actuator names in the MJCF.
std::string JointName(int joint);

}  // namespace aprl
