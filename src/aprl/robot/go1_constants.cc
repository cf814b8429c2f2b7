#include "aprl/robot/go1_constants.h"

#include <string>

namespace aprl {
namespace {

JointVector PerJointType(const std::array<double, 3>& values) {
  JointVector v;
  for (int j = 0; j < kNumJoints; ++j) v[j] = values[j % 3];
  return v;
}

}  // namespace

JointVector NominalPose() { return Eigen::Map<const JointVector>(kNominalPose.data()); }
JointVector JointLowerLimits() { return PerJointType(kJointMin); }
JointVector JointUpperLimits() { return PerJointType(kJointMax); }

std::string JointName(int joint) {
  return std::string(kLegNames[joint / 3]) + "_" + std::string(kJointTypeNames[joint % 3]);
}

}  // namespace aprl
