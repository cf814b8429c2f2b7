// `aprl train` and `aprl resume` against crashes, full disks and damaged files, run as a user runs them:
// a run killed (or out of disk space) at any point resumes to the uninterrupted run's result, and a resume
// never destroys what a folder holds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "testing/run_aprl.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

// kSmallRun for 200 steps with checkpoints at 60, 120, 180 and 200 and a two-episode evaluation at the end.
const std::string kRun = std::string(" --steps 200") + kSmallRun + " --set train.eval_seconds=0.5";

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Per process: CTest runs each test in its own process, two at a time, and CrashTest's suite set-up (the
// uninterrupted run) would otherwise be removed by the other test's while it is being read.
fs::path Folder(const std::string& name) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("train_command_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

// Every file under `dir` with its bytes and modification time.
std::map<std::string, std::pair<std::string, fs::file_time_type>> Snapshot(const fs::path& dir) {
  std::map<std::string, std::pair<std::string, fs::file_time_type>> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file())
      files[fs::relative(e.path(), dir).string()] = {ReadText(e.path()), e.last_write_time()};
  }
  return files;
}

// What must not depend on interruptions: every final/ file, metrics.csv without its timing columns (the
// last three) and summary.json without its timings.
struct RunResult {
  std::map<std::string, std::string> final_files;
  std::vector<std::string> metrics;
  nlohmann::json summary;
};

RunResult ResultOf(const fs::path& run) {
  RunResult r;
  for (const auto& e : fs::directory_iterator(run / "final"))
    r.final_files[e.path().filename()] = ReadText(e.path());
  std::ifstream in(run / "metrics.csv");
  for (std::string line; std::getline(in, line);) {
    for (int k = 0; k < 3; ++k) line = line.substr(0, line.rfind(','));
    r.metrics.push_back(line);
  }
  r.summary = nlohmann::json::parse(ReadText(run / "summary.json"));
  r.summary.erase("wall_seconds");
  r.summary.erase("env_steps_per_s");
  return r;
}

class CrashTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path whole = Folder("uninterrupted");
    const CommandRun run = RunAprl("train --out " + whole.string() + kRun);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    uninterrupted_ = new RunResult(ResultOf(whole));
    ASSERT_TRUE(uninterrupted_->summary.contains("eval"));
    ASSERT_EQ(uninterrupted_->final_files.size(), 6u);  // five networks and the manifest
  }
  static void TearDownTestSuite() { delete uninterrupted_; }

  // Trains with APRL_FAULT=`fault` (the run dies or fails there), then resumes once; the result must be the
  // uninterrupted run's.
  static void CrashAndResume(const std::string& fault) {
    SCOPED_TRACE(fault);
    std::string name = fault;
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
    const fs::path dir = Folder(name);
    const CommandRun crashed = RunAprl("train --out " + dir.string() + kRun, "APRL_FAULT=" + fault);
    ASSERT_NE(crashed.exit_code, 0) << "the fault never happened: " << crashed.err;
    const CommandRun resumed = RunAprl("resume --run " + dir.string());
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_THAT(resumed.out, HasSubstr("run complete"));
    const RunResult result = ResultOf(dir);
    EXPECT_EQ(result.final_files, uninterrupted_->final_files);
    EXPECT_EQ(result.metrics, uninterrupted_->metrics);
    EXPECT_EQ(result.summary, uninterrupted_->summary);
    const CommandRun again = RunAprl("resume --run " + dir.string());
    EXPECT_EQ(again.exit_code, 0) << again.err;
    EXPECT_THAT(again.out, HasSubstr("run already complete at step 200"));
  }

  static RunResult* uninterrupted_;
};

RunResult* CrashTest::uninterrupted_ = nullptr;

// After the last checkpoint: before final/, in the middle of one of its files, after it, during the
// evaluation; and the disk full while final/ or summary.json is written.
TEST_F(CrashTest, ResumeFinishesAnInterruptedEnding) {
  for (const char* fault : {"kill@finish", "kill@write:actor.safetensors", "kill@final", "kill@eval:1",
                            "fail@write:critics.safetensors", "fail@write:summary.json"}) {
    CrashAndResume(fault);
  }
}

// About 20 points across the whole run: seeded random steps, the middle of a checkpoint's files (killed, and
// out of disk space), and the ending.
TEST_F(CrashTest, RandomCrashesResumeToTheUninterruptedRun) {
  std::mt19937 rng(20261217);
  std::vector<std::string> faults = {"kill@write:replay.bin", "fail@write:state.json", "kill@eval:0",
                                     "kill@write:summary.json"};
  std::uniform_int_distribution<int> step(1, 199);
  for (int k = 0; k < 16; ++k) faults.push_back("kill@step:" + std::to_string(step(rng)));
  for (const std::string& fault : faults) CrashAndResume(fault);
}

// A run whose last step and checkpoint are done but whose final/ and summary.json are missing.
fs::path RunWithoutEnding(const std::string& name) {
  const fs::path dir = Folder(name);
  const CommandRun crashed = RunAprl("train --out " + dir.string() + kRun, "APRL_FAULT=kill@finish");
  EXPECT_NE(crashed.exit_code, 0);
  return dir;
}

TEST(ResumeTest, EveryCheckpointDamagedIsRefusedAndNothingChanges) {
  const fs::path dir = RunWithoutEnding("both_damaged");
  std::vector<fs::path> checkpoints;
  for (const auto& e : fs::directory_iterator(dir / "checkpoints")) checkpoints.push_back(e.path());
  ASSERT_EQ(checkpoints.size(), 2u);
  std::sort(checkpoints.begin(), checkpoints.end());
  fs::resize_file(checkpoints[0] / "replay.bin", 100);
  fs::remove(checkpoints[1] / "manifest.json");
  const auto before = Snapshot(dir);

  const CommandRun run = RunAprl("resume --run " + dir.string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr(checkpoints[0].string() + ": replay.bin truncated (100 of"));
  EXPECT_THAT(run.err, HasSubstr(checkpoints[1].string() + ": manifest.json missing"));
  EXPECT_THAT(run.err, HasSubstr("nothing in the run folder was changed"));
  EXPECT_THAT(run.err, HasSubstr("--force"));
  EXPECT_THAT(run.err, Not(HasSubstr("starting the run from its beginning")));
  EXPECT_EQ(Snapshot(dir), before);
}

TEST(ResumeTest, ARefusedCheckpointIsMovedAsideNotDeleted) {
  const fs::path dir = RunWithoutEnding("newest_damaged");
  const fs::path newest = dir / "checkpoints" / "step_0000000200";
  const std::string damaged = ReadText(newest / "agent.safetensors").substr(0, 50);
  WriteText(newest / "agent.safetensors", damaged);

  const CommandRun run = RunAprl("resume --run " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("refusing checkpoint " + newest.string()));
  const fs::path refused = dir / "checkpoints" / "refused" / "step_0000000200";
  EXPECT_EQ(ReadText(refused / "agent.safetensors"), damaged);
  EXPECT_THAT(ReadText(refused.string() + ".txt"), HasSubstr("agent.safetensors truncated"));
  // The run went on from step 180 and saved its own step 200.
  EXPECT_TRUE(fs::exists(newest / "manifest.json"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
}

TEST(ResumeTest, ASmallerTargetIsRefusedAndNothingChanges) {
  const fs::path dir = Folder("smaller_target");
  ASSERT_EQ(RunAprl("train --out " + dir.string() + kRun).exit_code, 0);
  const auto before = Snapshot(dir);
  const CommandRun run = RunAprl("resume --run " + dir.string() + " --steps 100");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("--steps 100 is below the run's train.steps (200)"));
  EXPECT_EQ(Snapshot(dir), before);
  EXPECT_THAT(ReadText(dir / "config.toml"), HasSubstr("steps = 200"));
}

TEST(TrainCommandTest, ACrossqRunResumesBitExactlyAfterSigterm) {
  const std::string run = " --config " + std::string(APRL_SOURCE_DIR) +
                          "/configs/aprl_crossq.toml --steps 200" + kSmallCrossqRun +
                          " --set train.eval_seconds=0.5";
  const fs::path whole = Folder("crossq_whole"), parts = Folder("crossq_parts");
  ASSERT_EQ(RunAprl("train --out " + whole.string() + run).exit_code, 0);
  // SIGTERM at step 130 (between checkpoints, mid-interval): the run checkpoints and exits 130.
  const CommandRun stopped = RunAprl("train --out " + parts.string() + run, "APRL_FAULT=term@step:130");
  EXPECT_EQ(stopped.exit_code, 130) << stopped.err;
  EXPECT_THAT(stopped.err, HasSubstr("stopped at step 130"));
  const CommandRun resumed = RunAprl("resume --run " + parts.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const RunResult a = ResultOf(whole), b = ResultOf(parts);
  EXPECT_EQ(a.final_files, b.final_files);
  EXPECT_EQ(a.metrics, b.metrics);
  EXPECT_EQ(a.summary, b.summary);
  // The exported networks hold the running statistics, under PyTorch's names.
  EXPECT_THAT(a.final_files.at("critics.safetensors"), HasSubstr("critic1.0.renorm.running_var"));
  EXPECT_THAT(a.final_files.at("actor.safetensors"), HasSubstr("actor.input_renorm.running_mean"));
}

double VelocityOf(const std::string& eval_json) {
  return nlohmann::json::parse(eval_json).at("forward_velocity_mps").at("mean").get<double>();
}

TEST(TrainCommandTest, TheEndingDeliversThePolicyFastestOnValidationEpisodes) {
  const fs::path dir = Folder("selection");
  ASSERT_EQ(RunAprl("train --out " + dir.string() + kRun).exit_code, 0);
  const nlohmann::json summary = nlohmann::json::parse(ReadText(dir / "summary.json"));
  const nlohmann::json& selection = summary.at("selection");
  EXPECT_EQ(selection.at("validation_seed"), 500);
  // the kept checkpoint before the end and the last step's policy, each as `aprl eval` measures it on the
  // validation episodes
  const nlohmann::json& candidates = selection.at("candidates");
  ASSERT_EQ(candidates.size(), 2u);
  int64_t fastest = 0;
  double best = -1e9;
  for (const nlohmann::json& c : candidates) {
    const int64_t step = c.at("step");
    const CommandRun validation = RunAprl("eval --json --run " + dir.string() + " --checkpoint " +
                                          std::to_string(step) + " --set eval.seed=500");
    ASSERT_EQ(validation.exit_code, 0) << validation.err;
    const double velocity = c.at("forward_velocity_mps").get<double>();
    EXPECT_EQ(velocity, VelocityOf(validation.out)) << step;
    if (velocity >= best) best = velocity, fastest = step;  // the later of equals
  }
  EXPECT_EQ(candidates[0].at("step"), 180);
  EXPECT_EQ(candidates[1].at("step"), 200);
  EXPECT_EQ(selection.at("policy_step"), fastest);
  // final/ holds that policy, and the summary's evaluation (on the evaluation episodes) is of it
  const nlohmann::json manifest = nlohmann::json::parse(ReadText(dir / "final" / "manifest.json"));
  EXPECT_EQ(manifest.at("step"), fastest);
  const CommandRun delivered = RunAprl("eval --json --run " + dir.string());
  const CommandRun chosen =
      RunAprl("eval --json --run " + dir.string() + " --checkpoint " + std::to_string(fastest));
  EXPECT_EQ(VelocityOf(delivered.out), VelocityOf(chosen.out));
  EXPECT_EQ(summary.at("eval").at("forward_velocity_mps").at("mean").get<double>(), VelocityOf(chosen.out));
  // Fine-tuning starts from it too; a summary naming a step without its checkpoint is refused.
  const CommandRun finetune = RunAprl("finetune --run " + dir.string() +
                                      " --scenario flat --steps 10 --out " + Folder("selection_ft").string());
  ASSERT_EQ(finetune.exit_code, 0) << finetune.err;
  EXPECT_THAT(finetune.out, HasSubstr("before fine-tuning (step " + std::to_string(fastest) + ")"));
  nlohmann::json edited = summary;
  edited["selection"]["policy_step"] = 7;
  WriteText(dir / "summary.json", edited.dump());
  const CommandRun missing = RunAprl("finetune --run " + dir.string() + " --scenario flat --steps 10 --out " +
                                     Folder("selection_ft_missing").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("delivers the policy of step 7 (summary.json, selection.policy_step)"));

  // Without the choice, final/ is the last step's.
  const fs::path last = Folder("no_selection");
  ASSERT_EQ(RunAprl("train --out " + last.string() + kRun + " --set eval.select_policy=false").exit_code, 0);
  EXPECT_FALSE(nlohmann::json::parse(ReadText(last / "summary.json")).contains("selection"));
  EXPECT_EQ(nlohmann::json::parse(ReadText(last / "final" / "manifest.json")).at("step"), 200);
  // Validation episodes that are also evaluation episodes are refused before any folder exists.
  const fs::path overlap_dir = Folder("overlap");
  const CommandRun overlap =
      RunAprl("train --out " + overlap_dir.string() + kRun + " --set eval.validation_seed=999");
  EXPECT_EQ(overlap.exit_code, 2);
  EXPECT_THAT(overlap.err, HasSubstr("eval.validation_seed = 999: its episodes overlap the evaluation's"));
  EXPECT_THAT(overlap.err, HasSubstr("use at most 998"));
  EXPECT_FALSE(fs::exists(overlap_dir));
}

TEST(TrainCommandTest, AnUnknownLearnerAndTheOtherLearnersKeyExitTwo) {
  const fs::path sac = Folder("sac");
  const CommandRun unknown = RunAprl("train --set agent.algorithm=sac --out " + sac.string());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("agent.algorithm"));
  EXPECT_THAT(unknown.err, HasSubstr("one of \"droq\" \"crossq\""));
  const CommandRun other = RunAprl("train --set crossq.utd=3 --out " + Folder("other_key").string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.err,
              HasSubstr("crossq.utd is a key of the crossq learner, but agent.algorithm is 'droq'"));
  EXPECT_FALSE(fs::exists(sac));
}

TEST(TrainCommandTest, ContinuingARunWithTheOtherLearnerIsRefusedNamingBoth) {
  const fs::path dir = Folder("droq_for_crossq");
  ASSERT_EQ(RunAprl("train --steps 60 --out " + dir.string() + kSmallRun).exit_code, 0);
  const CommandRun run = RunAprl("finetune --run " + dir.string() + " --scenario flat --steps 10 --out " +
                                 Folder("crossq_finetune").string() + " --set agent.algorithm=crossq");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("holds a droq agent"));
  EXPECT_THAT(run.err, HasSubstr("asks for a crossq agent"));
}

TEST(TrainCommandTest, BadNumbersAndAnEmptyFolderNameAreRefusedWithTheRealBounds) {
  const CommandRun steps = RunAprl("train --steps 0 --out " + Folder("zero_steps").string());
  EXPECT_EQ(steps.exit_code, 2);
  EXPECT_THAT(steps.err, HasSubstr("not in range 1 to 2147483647"));
  const CommandRun seed = RunAprl("train --seed -3 --out " + Folder("negative_seed").string());
  EXPECT_EQ(seed.exit_code, 2);
  EXPECT_THAT(seed.err, HasSubstr("not in range 0 to 2147483647"));
  const CommandRun resume = RunAprl("resume --run " + Folder("no_run").string() + " --steps -1");
  EXPECT_EQ(resume.exit_code, 2);
  EXPECT_THAT(resume.err, HasSubstr("not in range 1 to 2147483647"));
  for (const CommandRun* run : {&steps, &seed, &resume}) {
    EXPECT_THAT(run->err, Not(HasSubstr("17976931348623157"))) << "the largest double printed in full";
  }
  const CommandRun out = RunAprl("train --out '' --steps 5");
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_THAT(out.err, HasSubstr("--out '': give a folder name"));
}

}  // namespace
}  // namespace aprl
