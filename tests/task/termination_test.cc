#include "aprl/task/termination.h"

#include <gtest/gtest.h>

#include <numbers>

namespace aprl {
namespace {

EulerAngles Degrees(double roll, double pitch) {
  return {roll * std::numbers::pi / 180, pitch * std::numbers::pi / 180, 0.0};
}

TEST(TerminationTest, RollLimit) {
  const TaskSettings settings;  // 30°
  EXPECT_FALSE(IsFall(Degrees(29, 0), settings));
  EXPECT_FALSE(IsFall(Degrees(-29, 0), settings));
  EXPECT_TRUE(IsFall(Degrees(31, 0), settings));
  EXPECT_TRUE(IsFall(Degrees(-31, 0), settings));
}

TEST(TerminationTest, PitchLimits) {
  TaskSettings settings;
  settings.min_pitch_deg = -25;
  settings.max_pitch_deg = 20;
  EXPECT_FALSE(IsFall(Degrees(0, 19), settings));
  EXPECT_TRUE(IsFall(Degrees(0, 21), settings));
  EXPECT_FALSE(IsFall(Degrees(0, -24), settings));
  EXPECT_TRUE(IsFall(Degrees(0, -26), settings));
  EXPECT_FALSE(IsFall(Degrees(0, 0), settings));
}

}  // namespace
}  // namespace aprl
