// Every shipped preset loads, and the method presets set what DESIGN.md §4 says they differ in.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "aprl/train/config.h"

namespace aprl {
namespace {

std::filesystem::path ConfigDir() { return DefaultConfigPath().parent_path(); }

TEST(PresetsTest, EveryPresetLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ConfigDir())) {
    if (entry.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(LoadConfig(entry.path(), {})) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 8);
}

Config Preset(const std::string& name) { return LoadConfig(ConfigDir() / (name + ".toml"), {}); }

TEST(PresetsTest, MethodPresetsSetTheirLimits) {
  const std::map<std::string, std::string> modes = {
      {"aprl", "soft"},       {"reference", "soft"},       {"restricted", "box"},
      {"no_reg", "none"},     {"hard_constraint", "hard"}, {"non_adaptive", "soft"},
      {"reward_reg", "none"}, {"safety_critic", "none"}};
  for (const auto& [name, mode] : modes) EXPECT_EQ(Preset(name).limits.mode, mode) << name;
  EXPECT_FALSE(Preset("non_adaptive").limits.adaptive);
  EXPECT_TRUE(Preset("hard_constraint").limits.adaptive);
  EXPECT_GT(Preset("reward_reg").reward.action_cost_weight, 0.0);
  EXPECT_EQ(Preset("aprl").reward.action_cost_weight, 0.0);
  EXPECT_GT(Preset("safety_critic").safety.weight, 0.0);
}

TEST(PresetsTest, APRLWaitsAfterAShrinkAndAprlPaperIsAlgorithmOneAsWritten) {
  EXPECT_GT(Preset("aprl").limits.shrink_cooldown, 0);
  EXPECT_TRUE(Preset("aprl").task.hold_heading);
  const Config paper = Preset("aprl_paper");
  EXPECT_EQ(paper.limits.shrink_cooldown, 0);
  EXPECT_EQ(paper.limits.recovery_steps, 0);
  EXPECT_EQ(paper.limits.level_shift, 0.0);
  EXPECT_GT(Preset("aprl").limits.recovery_steps, 0);
  EXPECT_GT(Preset("aprl").limits.level_shift, 1.0);
  // The fit of a fresh policy inside A belongs to every soft-limit method, not to one surprise rule.
  EXPECT_GT(Preset("aprl").limits.fit_steps, 0);
  EXPECT_EQ(Preset("non_adaptive").limits.fit_steps, Preset("aprl").limits.fit_steps);
  // The one thing it changes, the surprise rule: with the cooldown and the recovery set back, it is aprl.
  Config same = paper;
  same.limits.shrink_cooldown = Preset("aprl").limits.shrink_cooldown;
  same.limits.recovery_steps = Preset("aprl").limits.recovery_steps;
  same.limits.level_shift = Preset("aprl").limits.level_shift;
  EXPECT_EQ(ConfigToToml(same), ConfigToToml(Preset("aprl")));
}

TEST(PresetsTest, ReferenceIsTheReleasedCode) {
  const Config c = Preset("reference");
  EXPECT_EQ(c.limits.penalty, "gated_l1");
  EXPECT_DOUBLE_EQ(c.limits.penalty_weight, 12.0);
  EXPECT_EQ(c.limits.error_signal, "ema_at_falls");
  EXPECT_TRUE(c.limits.restart_from_start);
  EXPECT_EQ(c.limits.reset_interval, 0);
  EXPECT_DOUBLE_EQ(c.limits.start, 0.35);
  EXPECT_DOUBLE_EQ(c.limits.end, 0.6);
  EXPECT_EQ(c.limits.growth_steps, 30000);
  EXPECT_DOUBLE_EQ(c.robot.interpolation_fraction, 0.4);
  EXPECT_DOUBLE_EQ(c.robot.actuator_torque_limit[0] * c.robot.power_protect_factor, 33.5 * 0.6);
  EXPECT_DOUBLE_EQ(c.task.min_pitch_deg, -25.0);
  EXPECT_DOUBLE_EQ(c.task.max_pitch_deg, 20.0);
  EXPECT_DOUBLE_EQ(c.sim.physics_dt, 0.005);
  EXPECT_FALSE(c.task.hold_heading);  // its target heading is the current one
  EXPECT_EQ(c.limits.shrink_cooldown, 0);
  EXPECT_EQ(c.limits.recovery_steps, 0);
  EXPECT_EQ(c.reward.lateral_weight, 0.0);
  EXPECT_EQ(c.limits.fit_steps, 0);  // its fresh policy acts as initialised
  EXPECT_EQ(c.limits.level_shift, 0.0);
}

}  // namespace
}  // namespace aprl
