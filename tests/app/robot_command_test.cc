// `aprl robot` as a user runs it, against the emulated Go1 in this process: a short real-time run writes
// the run folder with the control timing and the driver's counters; bad starts leave nothing behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "aprl/robot/go1/go1_emulator.h"
#include "testing/fresh_dir.h"
#include "testing/run_aprl.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;

// Small networks and a short warm-up: a run of a few seconds (and a second at most to wait at its end for the
// robot to be still: the emulator stands a damped robot up again after a second).
constexpr char kShortRun[] =
    " --local-port 0 --host 127.0.0.1 --set droq.utd=2 --set droq.batch_size=32"
    " --set agent.replay_capacity=1000 --set train.start_training=60 --set train.log_every=60"
    " --set train.checkpoint_every=60 --set real.rest_timeout=1";

struct Emulator {
  Emulator() : emulator(Settings()) { emulator.Start(); }
  ~Emulator() { emulator.Stop(); }
  static EmulatorSettings Settings() {
    EmulatorSettings e;
    e.port = 0;
    e.sim.scene = std::string(APRL_SOURCE_DIR) + "/assets/go1/scene_flat.xml";
    e.auto_reset = true;
    return e;
  }
  std::string port() const { return std::to_string(emulator.port()); }
  Go1Emulator emulator;
};

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RobotCommandTest, TrainsInRealTimeAndWritesTheRunFolder) {
  Emulator e;
  const std::filesystem::path dir = FreshDir("robot_run");
  const CommandRun run =
      RunAprl("robot --port " + e.port() + " --steps 120 --auto-reset --out " + dir.string() + kShortRun);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("run complete"));
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(dir / "summary.json"));
  EXPECT_EQ(summary["steps"], 120);
  for (const char* key :
       {"control_jitter_p50_ms", "control_jitter_p99_ms", "missed_deadlines", "updates_per_step"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_GT(summary["driver"]["received"].get<int64_t>(), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "final" / "actor.safetensors"));
  EXPECT_THAT(ReadFile(dir / "config.toml"), HasSubstr("max_pitch_deg = 25.0"));  // the go1_real preset

  // the same folder again is refused before anything in it changes
  const std::string metrics = ReadFile(dir / "metrics.csv");
  const CommandRun again =
      RunAprl("robot --port " + e.port() + " --steps 120 --auto-reset --out " + dir.string() + kShortRun);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.err, HasSubstr("--force"));
  EXPECT_EQ(ReadFile(dir / "metrics.csv"), metrics);
}

TEST(RobotCommandTest, CrossqTrainsInRealTimeAndAFinishedRunIsNeitherShortenedNorRetrained) {
  Emulator e;
  const std::filesystem::path dir = FreshDir("robot_crossq");
  const std::string robot = "robot --port " + e.port() + " --auto-reset";
  const CommandRun run = RunAprl(robot + " --steps 80 --out " + dir.string() +
                                 " --local-port 0 --host 127.0.0.1 --set agent.algorithm=crossq"
                                 " --set crossq.batch_size=32 --set agent.replay_capacity=1000"
                                 " --set train.start_training=40 --set train.log_every=40"
                                 " --set train.checkpoint_every=40 --set real.rest_timeout=1");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(ReadFile(dir / "final" / "critics.safetensors"), HasSubstr("critic0.1.renorm.running_var"));
  EXPECT_THAT(ReadFile(dir / "config.toml"), HasSubstr("algorithm = 'crossq'"));
  const std::string summary = ReadFile(dir / "summary.json");
  const CommandRun shorter = RunAprl(robot + " --resume " + dir.string() + " --steps 40");
  EXPECT_EQ(shorter.exit_code, 2);
  EXPECT_THAT(shorter.err, HasSubstr("--steps 40 is below the run's train.steps (80)"));
  const CommandRun again = RunAprl(robot + " --resume " + dir.string());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("run complete at step 80"));
  EXPECT_EQ(ReadFile(dir / "summary.json"), summary);
}

TEST(RobotCommandTest, WithoutAutoResetTheOperatorIsAskedAndEndOfInputStops) {
  Emulator e;
  const std::filesystem::path dir = FreshDir("robot_operator");
  const CommandRun run =
      RunAprl("robot --port " + e.port() + " --steps 120 --out " + dir.string() + kShortRun + " < /dev/null");
  EXPECT_EQ(run.exit_code, 130) << run.err;
  EXPECT_THAT(run.err, HasSubstr("press Enter"));
  EXPECT_THAT(run.err, HasSubstr("aprl robot --resume"));
}

TEST(RobotCommandTest, ARunCheckpointsByWallTimeAndAResumeWithNoCheckpointIsRefused) {
  Emulator e;
  const std::filesystem::path dir = FreshDir("robot_checkpoints");
  // steps checkpoints never fall due within the run; a checkpoint every second does
  const CommandRun run =
      RunAprl("robot --port " + e.port() + " --steps 120 --auto-reset --out " + dir.string() + kShortRun +
              " --set train.checkpoint_every=100000 --set real.checkpoint_seconds=1");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  int before_the_end = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "checkpoints"))
    before_the_end += entry.path().filename().string() < "step_0000000120" ? 1 : 0;
  EXPECT_GE(before_the_end, 1);

  // a run that stopped before its first checkpoint cannot be resumed: starting over would be a new run
  std::filesystem::remove_all(dir / "checkpoints");
  const std::string config = ReadFile(dir / "config.toml");
  const std::string metrics = ReadFile(dir / "metrics.csv");
  const CommandRun resume = RunAprl("robot --port " + e.port() + " --auto-reset --resume " + dir.string() +
                                    " --steps 240 --local-port 0 --host 127.0.0.1");
  EXPECT_EQ(resume.exit_code, 2);
  EXPECT_THAT(resume.err, HasSubstr("has no checkpoint to continue from"));
  EXPECT_THAT(resume.err, HasSubstr("--force"));
  EXPECT_EQ(ReadFile(dir / "config.toml"), config);
  EXPECT_EQ(ReadFile(dir / "metrics.csv"), metrics);
}

TEST(RobotCommandTest, ProbeListensWithoutMovingTheRobotAndGivesAVerdict) {
  Emulator e;
  const CommandRun run =
      RunAprl("robot --probe --seconds 1 --port " + e.port() + " --host 127.0.0.1 --local-port 0");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("idle commands only"));
  EXPECT_THAT(run.out, HasSubstr("verdict: OK, the 820-byte state layout"));
  EXPECT_TRUE(e.emulator.Damped());
  const CommandRun nobody = RunAprl("robot --probe --seconds 0.3 --port 9 --host 127.0.0.1 --local-port 0");
  EXPECT_EQ(nobody.exit_code, 1);
  EXPECT_THAT(nobody.out, HasSubstr("nothing arrived"));
}

TEST(RobotCommandTest, NoRobotIsAClearErrorAndLeavesNoRunFolder) {
  const std::filesystem::path dir = FreshDir("robot_nobody");
  // a port nobody serves
  const CommandRun run =
      RunAprl("robot --port 9 --set real.first_state_timeout=0.3 --out " + dir.string() + kShortRun);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("no state from the Go1 at 127.0.0.1:9 within 0.3 s"));
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(RobotCommandTest, BadOptionsExitTwo) {
  const CommandRun resume = RunAprl("robot --resume somewhere --out elsewhere");
  EXPECT_EQ(resume.exit_code, 2);
  EXPECT_THAT(resume.err, HasSubstr("--resume continues a run with its own config.toml"));
  const CommandRun size = RunAprl("robot --set real.state_size=810 --out x");
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_THAT(size.err, HasSubstr("real.state_size = 810"));
  EXPECT_EQ(RunAprl("robot --port 70000").exit_code, 2);
}

}  // namespace
}  // namespace aprl
