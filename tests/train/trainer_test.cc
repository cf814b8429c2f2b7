#include "aprl/train/trainer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "aprl/core/checksum.h"
#include "aprl/core/error.h"
#include "aprl/train/run_folder.h"
#include "testing/fresh_dir.h"
#include "testing/small_run.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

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
  EXPECT_EQ(IncompleteEnding(dir, config), std::nullopt);
}

TEST(RunFolderTest, AnEndingIsCompleteOnlyWithAllStepsTheEvaluationAndAnIntactFinalFolder) {
  const auto dir = FreshDir("ending");
  Config config = SmallRun(100);
  CreateRunFolder(dir, config, false);
  EXPECT_THAT(IncompleteEnding(dir, config).value_or(""), HasSubstr("summary.json is missing"));
  WriteFinalFolder(dir, 100, [](const std::filesystem::path& folder) {
    std::ofstream(folder / "actor.safetensors") << "weights";
  });
  AddToSummary(dir, "steps", 100);
  EXPECT_EQ(IncompleteEnding(dir, config), std::nullopt);
  config.train.steps = 200;  // extended by `resume --steps 200`
  EXPECT_THAT(IncompleteEnding(dir, config).value_or(""), HasSubstr("reports 100 of 200 steps"));
  config.train.steps = 100;
  config.train.eval_seconds = 20;
  EXPECT_THAT(IncompleteEnding(dir, config).value_or(""), HasSubstr("no end-of-training evaluation"));
  AddToSummary(dir, "eval", nlohmann::json::object());
  EXPECT_EQ(IncompleteEnding(dir, config), std::nullopt);
  std::ofstream(dir / kFinalFolder / "actor.safetensors") << "other weights";
  EXPECT_THAT(IncompleteEnding(dir, config).value_or(""), HasSubstr("actor.safetensors size mismatch"));
  std::filesystem::remove_all(dir / kFinalFolder);
  EXPECT_THAT(IncompleteEnding(dir, config).value_or(""), HasSubstr("final: folder missing"));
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

// Each method preset with each learner (`--set agent.algorithm=crossq` works on every preset).
TEST(TrainerTest, EveryMethodPresetTrainsWithEitherLearner) {
  // preset → whether it acts through the soft limit A (then its columns hold values, else they stay empty)
  const std::map<std::string, bool> presets = {
      {"aprl", true},          {"reference", true},       {"restricted", false},
      {"no_reg", false},       {"hard_constraint", true}, {"non_adaptive", true},
      {"reward_reg", false},   {"safety_critic", false},  {"aprl_crossq", true},
      {"no_reg_crossq", false}};
  for (const auto& [preset, uses_limit] : presets) {
    for (const std::string& algorithm : kAlgorithms) {
      const std::string name = preset + " " + algorithm;
      const auto dir = FreshDir("preset_" + preset + "_" + algorithm);
      const Config config = SmallRun(150, LoadConfig(DefaultConfigPath().parent_path() / (preset + ".toml"),
                                                     {"agent.algorithm=" + algorithm}));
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
      // the last row's interval has updates (from step 100)
      EXPECT_TRUE(std::isfinite(std::stod(MetricsColumn(dir, "q_mean").back()))) << name;
    }
  }
}

// limits.fit_steps: the fresh policy is fitted inside A just before it first acts and after a network
// reset, so the first steps of learning act inside the limit far more often than without the fit.
TEST(TrainerTest, TheFreshPolicyIsFittedInsideTheLimitBeforeItActsAndAfterAReset) {
  std::map<int, std::string> logs;
  // over steps 100-150: the share of action dimensions outside A, and the penalty of the actor's samples
  std::map<int, double> outside, penalty;
  for (const int fit_steps : {0, 1000}) {
    Config config = SmallRun(150);
    config.limits.fit_steps = fit_steps;
    config.limits.adaptive = false;
    config.limits.reset_interval = 250;  // > 125 calm steps × utd 2: a reset at step 126
    const auto dir = FreshDir("fit_" + std::to_string(fit_steps));
    CreateRunFolder(dir, config, false);
    Trainer trainer(config, dir, [&](const std::string& line) { logs[fit_steps] += line + "\n"; }, false);
    std::atomic<bool> stop{false};
    ASSERT_TRUE(trainer.Run(stop));
    outside[fit_steps] = std::stod(MetricsColumn(dir, "fraction_outside").back());
    penalty[fit_steps] = std::stod(MetricsColumn(dir, "penalty").back());
  }
  EXPECT_THAT(logs[1000], HasSubstr("step 100: the policy fitted inside A = "));
  EXPECT_THAT(logs[1000], HasSubstr("step 126: networks re-initialised"));
  EXPECT_THAT(logs[1000], HasSubstr("step 126: the policy fitted inside A = "));
  EXPECT_THAT(logs[0], Not(HasSubstr("fitted")));
  EXPECT_GT(outside[0], 0.5);
  EXPECT_LT(outside[1000], 0.75 * outside[0]);
  EXPECT_LT(penalty[1000], 0.2 * penalty[0]);
}

TEST(TrainerTest, StoppedAndResumedRunEqualsUninterruptedRun) {
  Config config = SmallRun(300);
  // Surprise counts from the first training step and shrinks often, so the limits' trace has shrinks; a
  // short cooldown, so that the resumed run must also carry the steps since the last shrink.
  config.limits.surprise_start = 0;
  config.limits.shrink_threshold = 0.5;
  config.limits.shrink_cooldown = 20;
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
  EXPECT_EQ(ReadFile(whole / kLimitsFile), ReadFile(parts / kLimitsFile));
  const std::string shrinks = ReadFile(whole / kShrinksFile);
  EXPECT_EQ(shrinks, ReadFile(parts / kShrinksFile));
  EXPECT_GT(std::count(shrinks.begin(), shrinks.end(), '\n'), 2);  // the header and shrinks on both sides of 130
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
  Trainer resumed(
      config, dir, [&](const std::string& s) { notices.push_back(s); }, false);
  EXPECT_EQ(resumed.ResumeFromCheckpoint(), 100);
  ASSERT_FALSE(notices.empty());
  EXPECT_THAT(notices.front(), HasSubstr("replay.bin"));
}

// Edits a checkpoint's state.json and updates its manifest, as if a writer of another kind had made it:
// only the trainer's own checks can refuse it then.
void EditState(const std::filesystem::path& checkpoint, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json state = nlohmann::json::parse(ReadFile(checkpoint / "state.json"));
  edit(state);
  const std::string text = state.dump();
  std::ofstream(checkpoint / "state.json", std::ios::binary) << text;
  nlohmann::json manifest = nlohmann::json::parse(ReadFile(checkpoint / "manifest.json"));
  manifest["files"]["state.json"] = {{"bytes", text.size()},
                                     {"crc32c", crc32c::Value(text.data(), text.size())}};
  std::ofstream(checkpoint / "manifest.json", std::ios::binary) << manifest.dump(2);
}

struct StateDamage {
  std::string name;
  std::function<void(nlohmann::json&)> edit;
  std::string reason;
};

void PrintTo(const StateDamage& damage, std::ostream* os) { *os << damage.name; }

class StateDamageTest : public testing::TestWithParam<StateDamage> {};

TEST_P(StateDamageTest, FallsBackToThePreviousCheckpointNamingTheFile) {
  const auto dir = FreshDir("state_" + GetParam().name);
  const Config config = SmallRun(300);
  CreateRunFolder(dir, config, false);
  std::atomic<bool> stop{false};
  {
    Trainer trainer(config, dir, Log, false);
    ASSERT_FALSE(trainer.Run(stop, 200));
  }
  const auto newest = CheckpointStore(dir).List().back();
  EditState(newest, GetParam().edit);
  CheckpointStore::Verify(newest);  // the files match their manifest: the state itself is refused
  std::vector<std::string> notices;
  Trainer resumed(
      config, dir, [&](const std::string& s) { notices.push_back(s); }, false);
  EXPECT_EQ(resumed.ResumeFromCheckpoint(), 100);
  ASSERT_FALSE(notices.empty());
  EXPECT_THAT(notices.front(), HasSubstr((newest / "state.json").string()));
  EXPECT_THAT(notices.front(), HasSubstr(GetParam().reason));
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoints" / "refused" / newest.filename() / "state.json"));
  ASSERT_TRUE(resumed.Run(stop));
}

INSTANTIATE_TEST_SUITE_P(
    Damages, StateDamageTest,
    testing::Values(StateDamage{"OtherFormat", [](nlohmann::json& s) { s["format"] = 7; },
                                "state format 7, this version of aprl reads format 1"},
                    StateDamage{"ObservationSize", [](nlohmann::json& s) { s["observation"].push_back(0.5); },
                                "the observation has 62 values, this task has 61"},
                    StateDamage{"StepOfAnotherCheckpoint", [](nlohmann::json& s) { s["step"] = 100; },
                                "says step 100 but its checkpoint is step_0000000200"}),
    [](const testing::TestParamInfo<StateDamage>& info) { return info.param.name; });

TEST(TrainerTest, ProgressLineShowsADashBeforeTheFirstEpisodeAndARecentRate) {
  ProgressFields fields{.step = 10, .total = 1000, .episode_return = std::nan(""), .forward_velocity = 0.25};
  EXPECT_EQ(ProgressText(fields),
            "step 10/1000 | 0.0 steps/s | ETA - | return - | v 0.25 m/s | A - | falls 0");
  fields.steps_per_second = 20;
  fields.episode_return = 412.54;
  fields.soft_limit = 0.3625;
  fields.falls = 4;
  EXPECT_EQ(ProgressText(fields),
            "step 10/1000 | 20.0 steps/s | ETA 0m50s | return 412.5 | v 0.25 m/s | A 0.362 | falls 4");

  // A warm-up at 400 steps/s for 10 s, then 20 steps/s: after a window of 60 s only the new rate counts.
  StepRate rate(60);
  double now = 0;
  int64_t step = 0;
  for (; now < 10; now += 1) rate.Add(now, step += 400);
  double latest = 0;
  for (; now < 100; now += 1) latest = rate.Add(now, step += 20);
  EXPECT_NEAR(latest, 20.0, 1e-9);
  rate.Clear();
  EXPECT_EQ(rate.Add(now, step), 0.0);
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
