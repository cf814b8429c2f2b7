#include "aprl/train/run_progress.h"

#include <gtest/gtest.h>

#include <fstream>

#include "aprl/train/run_folder.h"

namespace aprl {
namespace {

namespace fs = std::filesystem;

fs::path FreshRun(const std::string& name, int steps) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  Config config = LoadConfig({}, {});
  config.train.steps = steps;
  CreateRunFolder(dir, config, false);
  return dir;
}

void WriteMetrics(const fs::path& dir, const std::string& rows) {
  std::ofstream(dir / kMetricsFile) << "step,falls,forward_velocity,wall_s\n" << rows;
}

TEST(RunProgressTest, PendingWithoutConfig) {
  const fs::path dir = fs::path(::testing::TempDir()) / "progress_none";
  fs::remove_all(dir);
  EXPECT_EQ(ReadRunProgress(dir).state, RunProgress::State::kPending);
}

TEST(RunProgressTest, StartedRunReportsItsNewestRow) {
  const fs::path dir = FreshRun("progress_started", 3000);
  EXPECT_EQ(ReadRunProgress(dir).state, RunProgress::State::kStarted);
  WriteMetrics(dir, "1000,2,0.1,50\n2000,5,0.25,110\n2500,5");  // the last row was cut by a crash
  const RunProgress p = ReadRunProgress(dir);
  EXPECT_EQ(p.state, RunProgress::State::kStarted);
  EXPECT_EQ(p.step, 2000);
  EXPECT_EQ(p.total_steps, 3000);
  EXPECT_EQ(p.falls, 5);
  EXPECT_DOUBLE_EQ(p.forward_velocity, 0.25);
  EXPECT_DOUBLE_EQ(p.wall_seconds, 110);
  EXPECT_LT(p.seconds_since_update, 60);
}

TEST(RunProgressTest, FinishedWhenTheEndingIsComplete) {
  const fs::path dir = FreshRun("progress_finished", 2000);
  WriteMetrics(dir, "1000,2,0.1,50\n2000,5,0.25,110\n");
  WriteFinalFolder(dir, 2000,
                   [](const fs::path& folder) { std::ofstream(folder / "actor.safetensors") << "w"; });
  AddToSummary(dir, "steps", 1500);  // an older, shorter length: not finished
  EXPECT_EQ(ReadRunProgress(dir).state, RunProgress::State::kStarted);
  AddToSummary(dir, "steps", 2000);
  AddToSummary(dir, "falls", 6);
  AddToSummary(dir, "wall_seconds", 120.5);
  // killed during the end-of-training evaluation: still started, so that the sweep resumes it
  EXPECT_EQ(ReadRunProgress(dir).state, RunProgress::State::kStarted);
  AddToSummary(dir, "eval", nlohmann::json::object());
  const RunProgress p = ReadRunProgress(dir);
  EXPECT_EQ(p.state, RunProgress::State::kFinished);
  EXPECT_EQ(p.falls, 6);
  EXPECT_DOUBLE_EQ(p.wall_seconds, 120.5);
}

TEST(RunProgressTest, BrokenConfigIsUnreadableWithTheReason) {
  const fs::path dir = FreshRun("progress_broken", 2000);
  std::ofstream(dir / kRunConfigFile) << "[agent]\nutdd = 3\n";
  const RunProgress p = ReadRunProgress(dir);
  EXPECT_EQ(p.state, RunProgress::State::kUnreadable);
  EXPECT_NE(p.problem.find("utdd"), std::string::npos) << p.problem;
}

}  // namespace
}  // namespace aprl
