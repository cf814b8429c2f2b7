// The [limits] keys: their defaults, allowed choices and the cross-key checks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aprl/core/error.h"
#include "aprl/train/config.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::vector<std::string>& overrides) {
  try {
    LoadConfig({}, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LimitsConfigTest, KeysSetTheSettings) {
  const Config c =
      LoadConfig({}, {"limits.mode=\"hard\"", "limits.start=0.3", "limits.growth_steps=100",
                      "limits.error_signal=\"ema_at_falls\"", "limits.reset_interval=0",
                      "limits.restricted_range=[0.1, 0.2, 0.3]", "reward.action_cost_weight=0.5"});
  EXPECT_EQ(c.limits.mode, "hard");
  EXPECT_DOUBLE_EQ(c.limits.start, 0.3);
  EXPECT_EQ(c.limits.growth_steps, 100);
  EXPECT_EQ(c.limits.error_signal, "ema_at_falls");
  EXPECT_EQ(c.limits.reset_interval, 0);
  EXPECT_DOUBLE_EQ(c.limits.restricted_range[2], 0.3);
  EXPECT_DOUBLE_EQ(c.reward.action_cost_weight, 0.5);
}

TEST(LimitsConfigTest, ChoicesAndRangesAreChecked) {
  EXPECT_THAT(ErrorOf({"limits.mode=\"clip\""}), HasSubstr("one of \"soft\" \"hard\" \"box\" \"none\""));
  EXPECT_THAT(ErrorOf({"limits.penalty=\"l2\""}), HasSubstr("\"hinge\" \"gated_l1\""));
  EXPECT_THAT(ErrorOf({"limits.error_normalization=\"z\""}), HasSubstr("\"observation_std\""));
  EXPECT_THAT(ErrorOf({"limits.end=1.5"}), HasSubstr("limits.end = 1.5 is out of range"));
  EXPECT_THAT(ErrorOf({"limits.growth_steps=0"}), HasSubstr("out of range"));
  EXPECT_THAT(ErrorOf({"limits.shrink_factor=1.1"}), HasSubstr("out of range"));
}

TEST(LimitsConfigTest, CrossKeyChecksNameTheKeys) {
  EXPECT_THAT(ErrorOf({"limits.start=0.7"}),
              HasSubstr("limits.start = 0.700000 exceeds limits.end = 0.600000"));
  EXPECT_THAT(ErrorOf({"limits.start=0"}), HasSubstr("limits.start = 0.000000 must be above 0"));
  EXPECT_THAT(ErrorOf({"limits.min_restart=0.4"}),
              HasSubstr("limits.min_restart = 0.400000 exceeds limits.start"));
  EXPECT_EQ(ErrorOf({"limits.min_restart=0.35"}), "");
  EXPECT_THAT(ErrorOf({"limits.shrink_factor=0"}), HasSubstr("limits.shrink_factor must be above 0"));
  EXPECT_THAT(ErrorOf({"limits.reset_interval=5"}),
              HasSubstr("limits.reset_interval = 5 is below droq.utd = 20"));
  EXPECT_EQ(ErrorOf({"limits.reset_interval=5", "droq.utd=5"}), "");
}

}  // namespace
}  // namespace aprl
