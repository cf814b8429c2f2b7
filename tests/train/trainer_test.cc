#include "aprl/train/trainer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aprl/core/error.h"
#include "aprl/train/run_folder.h"
#include "testing/fresh_dir.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;

// A run small enough for CI: small layers, utd 2, the released code's 5 ms physics step.
Config SmallRun(int steps, Config c = LoadConfig({}, {})) {
  c.train.steps = steps;
  c.train.start_training = 100;
  c.train.log_every = 50;
  c.train.checkpoint_every = 100;
  c.train.eval_seconds = 0;
  c.agent.utd = 2;
  c.agent.batch_size = 32;
  c.agent.actor_hidden = c.agent.critic_hidden = c.agent.dynamics_hidden = {32, 32};
  c.agent.replay_capacity = 1000;
  c.sim.physics_dt = 0.005;
  c.limits.growth_steps = 200;
  return c;
}


std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// metrics.csv without the timing columns (the last three), which are the only ones allowed to differ.
std::vector<std::string> MetricsWithoutTiming(const std::filesystem::path& run) {
  std::vector<std::string> rows;
  std::ifstream in(run / kMetricsFile);
  for (std::string line; std::getline(in, line);) {
    for (int k = 0; k < 3; ++k) line = line.substr(0, line.rfind(','));
    rows.push_back(line);
  }
  return rows;
}

void Log(const std::string&) {}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

TEST(TrainerTest, ShortRunWritesMetricsCheckpointsAndFinalNetworks) {
  const auto dir = FreshDir("short_run");
  const Config config = SmallRun(200);
  CreateRunFolder(dir, config, false);
  Trainer trainer(config, dir, Log, false);
  std::atomic<bool> stop{false};
  ASSERT_TRUE(trainer.Run(stop));
  EXPECT_EQ(MetricsWithoutTiming(dir).size(), 1u + 200 / 50);  // header and one row per 50 steps
  for (const char* name : {"actor", "critics", "target_critics", "dynamics", "temperature"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / kFinalFolder / (std::string(name) + ".safetensors"))) << name;
  }
  EXPECT_THAT(ReadFile(dir / kSummaryFile), HasSubstr("\"steps\": 200"));
  EXPECT_EQ(CheckpointStore(dir).List().size(), 2u);  // steps 100 and 200, the newest two
}

// One column of metrics.csv, by name, as text.
std::vector<std::string> MetricsColumn(const std::filesystem::path& run, const std::string& name) {
  std::ifstream in(run / kMetricsFile);
  std::string line;
  std::getline(in, line);
  const auto header = Split(line);
  const auto index = std::find(header.begin(), header.end(), name) - header.begin();
  std::vector<std::string> values;
  while (std::getline(in, line)) values.push_back(Split(line).at(index));
  return values;
}

TEST(TrainerTest, EveryMethodPresetTrains) {
  // preset → whether it acts through the soft limit A (then its columns hold values, else they stay empty)
  const std::map<std::string, bool> presets = {
      {"aprl", true},        {"reference", true},       {"restricted", false},
      {"no_reg", false},     {"hard_constraint", true}, {"non_adaptive", true},
      {"reward_reg", false}, {"safety_critic", false}};
  for (const auto& [name, uses_limit] : presets) {
    const auto dir = FreshDir("preset_" + name);
    const Config config =
        SmallRun(150, LoadConfig(DefaultConfigPath().parent_path() / (name + ".toml"), {}));
    CreateRunFolder(dir, config, false);
    Trainer trainer(config, dir, Log, false);
    std::atomic<bool> stop{false};
    ASSERT_TRUE(trainer.Run(stop)) << name;
    const auto velocity = MetricsColumn(dir, "forward_velocity");
    ASSERT_EQ(velocity.size(), 3u) << name;
    for (const auto& v : velocity) EXPECT_TRUE(std::isfinite(std::stod(v))) << name << " " << v;
    for (const auto& a : MetricsColumn(dir, "soft_limit")) {
      EXPECT_EQ(std::isfinite(std::stod(a)), uses_limit) << name << " " << a;
    }
  }
}

TEST(TrainerTest, StoppedAndResumedRunEqualsUninterruptedRun) {
  const Config config = SmallRun(300);
  std::atomic<bool> stop{false};
  const auto whole = FreshDir("whole");
  CreateRunFolder(whole, config, false);
  {
    Trainer trainer(config, whole, Log, false);
    ASSERT_TRUE(trainer.Run(stop));
  }
  const auto parts = FreshDir("parts");
  CreateRunFolder(parts, config, false);
  {
    Trainer first(config, parts, Log, false);
    ASSERT_FALSE(first.Run(stop, 130));  // mid-interval and between checkpoints, as a signal would
  }
  {
    Trainer second(LoadRunConfig(parts), parts, Log, false);
    EXPECT_EQ(second.ResumeFromCheckpoint(), 130);
    ASSERT_TRUE(second.Run(stop));
  }
  for (const char* name : {"actor", "critics", "target_critics", "dynamics", "temperature"}) {
    const std::string file = std::string(name) + ".safetensors";
    EXPECT_EQ(ReadFile(whole / kFinalFolder / file), ReadFile(parts / kFinalFolder / file)) << file;
  }
  EXPECT_EQ(MetricsWithoutTiming(whole), MetricsWithoutTiming(parts));
}

TEST(TrainerTest, CorruptNewestCheckpointFallsBackToThePreviousOne) {
  const auto dir = FreshDir("corrupt");
  Config config = SmallRun(300);
  CreateRunFolder(dir, config, false);
  std::atomic<bool> stop{false};
  {
    Trainer trainer(config, dir, Log, false);
    ASSERT_FALSE(trainer.Run(stop, 200));
  }
  const auto checkpoints = CheckpointStore(dir).List();
  ASSERT_EQ(checkpoints.size(), 2u);
  {
    std::fstream f(checkpoints.back() / "replay.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x7f');
  }
  std::vector<std::string> notices;
  Trainer resumed(config, dir, [&](const std::string& s) { notices.push_back(s); }, false);
  EXPECT_EQ(resumed.ResumeFromCheckpoint(), 100);
  ASSERT_FALSE(notices.empty());
  EXPECT_THAT(notices.front(), HasSubstr("replay.bin"));
}

TEST(TrainerTest, NonFiniteWeightsStopTrainingAndKeepTheLastCheckpoint) {
  const auto dir = FreshDir("diverged");
  const Config config = SmallRun(300);
  CreateRunFolder(dir, config, false);
  std::atomic<bool> stop{false};
  {
    Trainer trainer(config, dir, Log, false);
    ASSERT_FALSE(trainer.Run(stop, 150));
  }
  Trainer trainer(config, dir, Log, false);
  ASSERT_EQ(trainer.ResumeFromCheckpoint(), 150);
  trainer.agent().actor().network().parameters()[0]->value(0, 0) = std::numeric_limits<float>::quiet_NaN();
  try {
    trainer.Run(stop);
    FAIL() << "a NaN weight must stop training";
  } catch (const TrainingDiverged& e) {
    EXPECT_THAT(e.what(), HasSubstr("non-finite action"));
  }
  const auto latest = CheckpointStore(dir).LatestValid(Log);
  ASSERT_TRUE(latest.has_value());
  EXPECT_EQ(CheckpointStore::StepOf(*latest), 150);
}

TEST(RunFolderTest, ExistingRunIsRefusedUnlessForced) {
  const auto dir = FreshDir("existing");
  const Config config = SmallRun(100);
  CreateRunFolder(dir, config, false);
  try {
    CreateRunFolder(dir, config, false);
    FAIL() << "an existing run must be refused";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("already holds a run"));
    EXPECT_THAT(e.what(), HasSubstr("--force"));
  }
  EXPECT_NO_THROW(CreateRunFolder(dir, config, true));
  EXPECT_EQ(ConfigToToml(LoadRunConfig(dir)), ConfigToToml(config));
}

}  // namespace
}  // namespace aprl

namespace aprl {
namespace {

TEST(TrainerTest, SafetyCriticRunResumesExactlyAndSavesTheCritic) {
  Config config = SmallRun(250);
  config.limits.mode = "none";
  config.safety.weight = 300;
  config.safety.hidden = {32, 32};
  std::atomic<bool> stop{false};
  const auto whole = FreshDir("safety_whole"), parts = FreshDir("safety_parts");
  CreateRunFolder(whole, config, false);
  CreateRunFolder(parts, config, false);
  {
    Trainer trainer(config, whole, Log, false);
    ASSERT_TRUE(trainer.Run(stop));
  }
  {
    Trainer first(config, parts, Log, false);
    ASSERT_FALSE(first.Run(stop, 170));
  }
  {
    Trainer second(config, parts, Log, false);
    ASSERT_EQ(second.ResumeFromCheckpoint(), 170);
    ASSERT_TRUE(second.Run(stop));
  }
  const std::string file = "safety_critic.safetensors";
  ASSERT_TRUE(std::filesystem::exists(whole / kFinalFolder / file));
  EXPECT_EQ(ReadFile(whole / kFinalFolder / file), ReadFile(parts / kFinalFolder / file));
  EXPECT_EQ(MetricsWithoutTiming(whole), MetricsWithoutTiming(parts));
}

}  // namespace
}  // namespace aprl
