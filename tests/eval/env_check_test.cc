#include "aprl/eval/env_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aprl/task/observation.h"
#include "aprl/task/walk_reward.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;

EnvCheckReport Standing() {
  EnvCheckReport r;
  r.trunk_height_m = 0.23;
  r.upright = true;
  return r;
}

TEST(EnvCheckTest, StandingProblemNamesWhatIsWrong) {
  const EnvCheckSettings settings;
  EXPECT_EQ(StandingProblem(Standing(), settings), "");
  EnvCheckReport low = Standing();
  low.trunk_height_m = 0.1;
  EXPECT_THAT(StandingProblem(low, settings), HasSubstr("outside the standing band [0.2, 0.32] m"));
  EnvCheckReport fallen = Standing();
  fallen.upright = false;
  EXPECT_THAT(StandingProblem(fallen, settings), HasSubstr("fall condition"));
}

TEST(EnvCheckTest, RunOnTheFlatSceneStands) {
  SimSettings sim;
  sim.scene = std::string(APRL_SOURCE_DIR) + "/assets/go1/scene_flat.xml";
  EnvCheckSettings settings;
  settings.hold_seconds = 1.5;
  settings.timing_steps = 20;
  const EnvCheckReport r = RunEnvCheck(sim, RobotSettings{}, TaskSettings{}, RewardSettings{}, 0, settings);
  EXPECT_TRUE(r.stands) << StandingProblem(r, settings);
  EXPECT_EQ(r.obs_dim, ObservationDim(TaskSettings{}.hold_heading));
  EXPECT_EQ(r.reward_terms.size(), static_cast<size_t>(kNumRewardTerms));
  EXPECT_DOUBLE_EQ(r.hold_seconds, 1.5);
  const nlohmann::json j = ToJson(r);
  for (const char* key : {"obs_dim", "action_dim", "total_mass_kg", "trunk_height_m", "upright",
                          "max_abs_roll_deg", "max_abs_pitch_deg", "realtime_factor", "reward_terms"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

}  // namespace
}  // namespace aprl
