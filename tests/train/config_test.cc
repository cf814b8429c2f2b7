#include "aprl/train/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "aprl/core/error.h"
#include "aprl/train/run_folder.h"
#include "testing/fresh_dir.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;

std::filesystem::path WriteFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::filesystem::path& path, const std::vector<std::string>& overrides = {}) {
  try {
    LoadConfig(path, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigTest, DefaultPresetEqualsBuiltInDefaults) {
  // configs/aprl.toml is documentation of the defaults: it must not drift from the settings structs.
  EXPECT_EQ(ConfigToToml(LoadConfig(DefaultConfigPath(), {})), ConfigToToml(Config{}));
  // and it lists every key, as `aprl show-config` prints them
  std::ifstream in(DefaultConfigPath());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr(ConfigToToml(Config{})));
}

TEST(ConfigTest, FileAndOverridesSetValues) {
  const auto path = WriteFile("a.toml", "[droq]\nutd = 10\nactor_hidden = [64, 32]\n[robot]\nkp = 25\n");
  const Config c =
      LoadConfig(path, {"droq.utd=5", "sim.scene=assets/go1/other.xml", "task.velocity_noise_std=0"});
  EXPECT_EQ(c.agent.droq.common.utd, 5);
  EXPECT_EQ(c.agent.droq.common.actor_hidden, (std::vector<int>{64, 32}));
  EXPECT_DOUBLE_EQ(c.robot.kp, 25.0);  // an integer is accepted for a number
  EXPECT_EQ(c.sim.scene, "assets/go1/other.xml");
  EXPECT_DOUBLE_EQ(c.task.velocity_noise_std, 0.0);
}

TEST(ConfigTest, UnknownKeyNamesClosestKey) {
  const auto path = WriteFile("b.toml", "[agent]\nutdd = 10\n");
  const std::string error = ErrorOf(path);
  EXPECT_THAT(error, HasSubstr("unknown config key 'agent.utdd'"));
  EXPECT_THAT(error, HasSubstr("did you mean 'droq.utd'"));
  EXPECT_THAT(ErrorOf({}, {"robots.kp=3"}), HasSubstr("did you mean 'robot.kp'"));
  // A right name under the wrong section points to the right section.
  EXPECT_THAT(ErrorOf({}, {"task.kp=3"}), HasSubstr("did you mean 'robot.kp'"));
}

TEST(ConfigTest, LearnerKeysOfTheOldLayoutMoveToDroqOnlyInAFileOfThatLayout) {
  // A run folder's config.toml from before the second learner: its [agent] keys were DroQ's.
  const auto old = WriteFile("old.toml", "[agent]\nutd = 10\ntau = 0.01\nthreads = 1\n");
  const Config c = LoadConfig(old, {});
  EXPECT_EQ(c.agent.droq.common.utd, 10);
  EXPECT_DOUBLE_EQ(c.agent.droq.tau, 0.01);
  EXPECT_EQ(c.agent.threads, 1);
  EXPECT_EQ(c.agent.algorithm, "droq");
  // In a file of the new layout the old keys are refused, naming both learners' keys.
  const auto mixed = WriteFile("mixed.toml", "[agent]\nalgorithm = 'crossq'\nutd = 3\n");
  EXPECT_THAT(ErrorOf(mixed),
              HasSubstr("unknown config key 'agent.utd'; did you mean 'droq.utd' or 'crossq.utd'?"));
  EXPECT_THAT(ErrorOf({}, {"agent.batch_size=64"}), HasSubstr("'droq.batch_size' or 'crossq.batch_size'"));
}

TEST(ConfigTest, EachLearnerHasItsOwnDefaultsAndAKeyOfTheOtherLearnerIsRefused) {
  const Config droq = LoadConfig({}, {});
  EXPECT_EQ(droq.agent.learner().utd, 20);
  const Config crossq = LoadConfig({}, {"crossq.utd=2", "agent.algorithm=crossq"});  // in either order
  EXPECT_EQ(crossq.agent.learner().utd, 2);
  EXPECT_DOUBLE_EQ(crossq.agent.learner().adam_beta1, 0.5);
  EXPECT_DOUBLE_EQ(crossq.agent.learner().critic_lr, 1e-3);
  const std::string other = ErrorOf({}, {"crossq.utd=2"});
  EXPECT_THAT(other, HasSubstr("--set crossq.utd=2: crossq.utd is a key of the crossq learner, but "
                               "agent.algorithm is 'droq'"));
  EXPECT_THAT(other, HasSubstr("--set agent.algorithm=crossq"));
  EXPECT_THAT(ErrorOf({}, {"agent.algorithm=crossq", "droq.tau=0.1"}),
              HasSubstr("a key of the droq learner"));
  const std::string unknown = ErrorOf({}, {"agent.algorithm=sac"});
  EXPECT_THAT(unknown, HasSubstr("agent.algorithm"));
  EXPECT_THAT(unknown, HasSubstr("droq"));
  EXPECT_THAT(unknown, HasSubstr("crossq"));
}

TEST(ConfigTest, WrongTypeNamesKeyValueAndAllowed) {
  const std::string error = ErrorOf({}, {"droq.utd=\"many\""});
  EXPECT_THAT(error, HasSubstr("droq.utd = 'many' has the wrong type"));
  EXPECT_THAT(error, HasSubstr("an integer in [1, 1000]"));
  EXPECT_THAT(ErrorOf({}, {"droq.utd=2.5"}), HasSubstr("has the wrong type"));
  EXPECT_THAT(ErrorOf({}, {"droq.critic_layer_norm=1"}), HasSubstr("true or false"));
  EXPECT_THAT(ErrorOf({}, {"droq.actor_hidden=[64, 1.5]"}), HasSubstr("has the wrong type"));
}

TEST(ConfigTest, OutOfRangeNamesRange) {
  const std::string error = ErrorOf({}, {"robot.power_protect_factor=1.5"});
  EXPECT_THAT(error, HasSubstr("robot.power_protect_factor = 1.5 is out of range"));
  EXPECT_THAT(error, HasSubstr("[0.05, 1.0]"));
  EXPECT_THAT(ErrorOf({}, {"droq.utd=0"}), HasSubstr("out of range"));
  EXPECT_THAT(ErrorOf({}, {"robot.actuator_torque_limit=[1, 2, -3]"}), HasSubstr("out of range"));
}

TEST(ConfigTest, FileErrorsNameTheFile) {
  EXPECT_THAT(ErrorOf("/nonexistent/x.toml"), HasSubstr("/nonexistent/x.toml does not exist"));
  const auto bad = WriteFile("c.toml", "[agent\nutd = 3\n");
  EXPECT_THAT(ErrorOf(bad), HasSubstr("c.toml line 1"));
  EXPECT_THAT(ErrorOf({}, {"droq.utd"}), HasSubstr("expected section.key=value"));
}

TEST(ConfigTest, CrossKeyChecks) {
  EXPECT_THAT(ErrorOf({}, {"sim.physics_dt=0.003"}), HasSubstr("not a multiple of sim.physics_dt"));
  EXPECT_THAT(ErrorOf({}, {"task.filter_cutoff_hz=12"}), HasSubstr("Nyquist"));
  EXPECT_THAT(ErrorOf({}, {"real.velocity_source=\"odometry\""}),
              HasSubstr("real.velocity_source = \"odometry\" needs real.odometry_port (1-65535)"));
  EXPECT_EQ(ErrorOf({}, {"real.velocity_source=\"odometry\"", "real.odometry_port=9870"}), "");
  EXPECT_THAT(ErrorOf({}, {"real.velocity_source=\"camera\""}), HasSubstr("estimator"));
}

TEST(ConfigTest, ResolvedTomlLoadsBackIdentically) {
  const Config original = LoadConfig({}, {"droq.utd=7", "droq.tau=0.1234567890123", "robot.kd=0.3"});
  const auto path = WriteFile("resolved.toml", ConfigToToml(original));
  EXPECT_EQ(ConfigToToml(LoadConfig(path, {})), ConfigToToml(original));
  EXPECT_EQ(LoadConfig(path, {}).agent.droq.tau, 0.1234567890123);
}

TEST(ConfigTest, ARunFolderWrittenBeforeAKeyKeepsTheOldMeaningAPresetGetsTheDefault) {
  // task.hold_heading came after these runs; they ran on the released task (false), whatever today's default;
  // limits.shrink_cooldown too (Algorithm 1 as written, 0).
  const std::string old_run = std::string(kResolvedConfigHeader) + ": ...\n\n[task]\naction_range = 1.0\n";
  const Config old = LoadConfig(WriteFile("old_run.toml", old_run), {});
  EXPECT_FALSE(old.task.hold_heading);
  EXPECT_EQ(old.task.path_lookahead, 0.0);   // they held the start heading itself
  EXPECT_EQ(old.limits.shrink_cooldown, 0);  // nor these
  EXPECT_EQ(old.limits.recovery_steps, 0);
  EXPECT_EQ(old.reward.lateral_weight, 0.0);
  EXPECT_EQ(old.agent.matmul, "eigen");    // the products of every run before agent.matmul
  EXPECT_EQ(old.limits.fit_steps, 0);      // their fresh policies acted as initialised
  EXPECT_EQ(old.limits.level_shift, 0.0);  // nor did a level shift shrink
  EXPECT_FALSE(old.eval.select_policy);    // and final/ held the last step's policy
  EXPECT_TRUE(Config{}.eval.select_policy);
  EXPECT_FALSE(LoadConfig(WriteFile("old_run_no_task.toml", std::string(kResolvedConfigHeader) + "\n"), {})
                   .task.hold_heading);
  // A file that says it keeps its value; a preset without the header gets the default.
  EXPECT_TRUE(LoadConfig(WriteFile("run_on.toml", old_run + "hold_heading = true\n"), {}).task.hold_heading);
  EXPECT_EQ(LoadConfig(WriteFile("preset.toml", "[task]\naction_range = 1.0\n"), {}).task.hold_heading,
            Config{}.task.hold_heading);
  // A run folder written today loads back to its own value.
  Config today;
  today.task.hold_heading = !Config{}.task.hold_heading;
  const auto dir = FreshDir("run_config_today");
  std::filesystem::create_directories(dir);
  WriteRunConfig(dir, today);
  EXPECT_EQ(LoadConfig(dir / kRunConfigFile, {}).task.hold_heading, today.task.hold_heading);
}

}  // namespace
}  // namespace aprl
