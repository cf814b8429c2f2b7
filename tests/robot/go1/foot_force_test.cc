#include "aprl/robot/go1/foot_force.h"

#include <gtest/gtest.h>

namespace aprl {
namespace {

TEST(FootForceTest, NoContactIsZeroAndContactIsFiftyNewtons) {
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_DOUBLE_EQ(FootForceNewtons(leg, static_cast<int16_t>(go1::kFootForceNoContact[leg])), 0.0);
    EXPECT_DOUBLE_EQ(FootForceNewtons(leg, static_cast<int16_t>(go1::kFootForceContact[leg])), 50.0);
  }
  // the released code's contact threshold 0.8 n + 0.2 h is 10 N (FR: 0.8·36 + 0.2·120 = 52.8)
  EXPECT_NEAR(FootForceNewtons(0, 53), 10.0 + 0.2 * 50.0 / 84.0, 1e-9);
}

TEST(FootForceTest, RawAndNewtonsRoundTripWithinOneCount) {
  for (int leg = 0; leg < 4; ++leg) {
    for (double newtons : {0.0, 7.5, 33.0, 120.0}) {
      const double per_count = 50.0 / (go1::kFootForceContact[leg] - go1::kFootForceNoContact[leg]);
      EXPECT_NEAR(FootForceNewtons(leg, FootForceRaw(leg, newtons)), newtons, per_count);
    }
  }
  EXPECT_EQ(FootForceRaw(2, 1e9), 32767);  // saturated, not wrapped
  EXPECT_EQ(FootForceRaw(2, -1e9), -32768);
}

}  // namespace
}  // namespace aprl
