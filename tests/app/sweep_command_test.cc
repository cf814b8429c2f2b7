// `aprl sweep` as a user runs it: a local pool, an interrupted and continued sweep, the Slurm script, and a
// real single-node Slurm started by the test (skipped, with the reason, where Slurm cannot start).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "aprl/core/child_process.h"
#include "aprl/train/run_folder.h"
#include "aprl/train/run_progress.h"
#include "testing/fresh_dir.h"
#include "testing/run_aprl.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// Rows of `aprl sweep --status` whose state column is `state`.
int RowsInState(const std::string& status, const std::string& state) {
  std::istringstream lines(status);
  int n = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string run, column;
    fields >> run >> column;
    n += column == state ? 1 : 0;
  }
  return n;
}

std::string Read(const fs::path& path) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

std::string TwoByTwo(const fs::path& dir, int steps) {
  return "sweep --methods aprl,restricted --seeds 0-1 --steps " + std::to_string(steps) + " --out " +
         dir.string() + kSmallRun;
}

TEST(SweepCommandTest, LocalPoolRunsTheGridAndARestartSkipsFinishedRuns) {
  const fs::path dir = FreshDir("sweep_local");
  const CommandRun first = RunAprl(TwoByTwo(dir, 120) + " --jobs 2");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_THAT(first.out, HasSubstr("4 of 4 runs finished"));
  for (const char* run : {"aprl_s0", "aprl_s1", "restricted_s0", "restricted_s1"}) {
    EXPECT_EQ(ReadRunProgress(dir / run).state, RunProgress::State::kFinished) << run;
    EXPECT_TRUE(fs::exists(dir / "logs" / (std::string(run) + ".log"))) << run;
  }
  EXPECT_EQ(LoadRunConfig(dir / "restricted_s1").run.seed, 1);
  EXPECT_EQ(LoadRunConfig(dir / "restricted_s1").agent.droq.common.utd, 2);
  const auto sweep = ReadJsonFile(dir / "sweep.json");
  ASSERT_TRUE(sweep);
  for (const auto& run : (*sweep)["runs"]) EXPECT_EQ(run["state"], "finished") << run;

  const auto written = fs::last_write_time(dir / "aprl_s0" / kMetricsFile);
  const CommandRun again = RunAprl(TwoByTwo(dir, 120));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("4 of 4 runs finished; 0 to run"));
  EXPECT_EQ(fs::last_write_time(dir / "aprl_s0" / kMetricsFile), written);

  const CommandRun status = RunAprl("sweep --status " + dir.string());
  ASSERT_EQ(status.exit_code, 0) << status.err;
  EXPECT_EQ(RowsInState(status.out, "finished"), 4) << status.out;
  EXPECT_THAT(status.out, HasSubstr("120/120"));
  EXPECT_THAT(status.out, HasSubstr("4 of 4 runs finished"));

  const CommandRun other = RunAprl(TwoByTwo(dir, 200));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.err, HasSubstr("another grid"));
}

TEST(SweepCommandTest, StoppedSweepResumesItsRunFromTheCheckpoint) {
  const fs::path dir = FreshDir("sweep_stop");
  const fs::path log = FreshDir("sweep_stop.log");
  ChildProcess sweep({"/bin/sh", "-c",
                      "exec " + std::string(APRL_BINARY) +
                          " sweep --methods aprl --seeds 3 --steps 1500 --out " + dir.string() + kSmallRun},
                     log);
  const fs::path checkpoint = dir / "aprl_s3" / "checkpoints" / "step_0000000060";
  for (int i = 0; i < 600 && !fs::exists(checkpoint); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(checkpoint)) << Read(log);
  sweep.Terminate();
  EXPECT_EQ(sweep.Wait(), 130) << Read(log);
  const RunProgress stopped = ReadRunProgress(dir / "aprl_s3");
  EXPECT_EQ(stopped.state, RunProgress::State::kStarted);
  EXPECT_LT(stopped.step, 1500);
  EXPECT_EQ((*ReadJsonFile(dir / "sweep.json"))["runs"][0]["state"], "stopped");

  const CommandRun resumed = RunAprl("sweep --out " + dir.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("resume --run"));
  EXPECT_THAT(Read(dir / "logs" / "aprl_s3.log"), HasSubstr("resumed from"));
  EXPECT_EQ(ReadRunProgress(dir / "aprl_s3").state, RunProgress::State::kFinished);
}

TEST(SweepCommandTest, BadOptionsExitTwoAndWriteNothing) {
  const fs::path dir = FreshDir("sweep_bad_options");
  EXPECT_EQ(RunAprl("sweep --methods aprl,nope --seeds 0 --out " + dir.string()).exit_code, 2);
  EXPECT_EQ(RunAprl("sweep --methods aprl --seeds 2-1 --out " + dir.string()).exit_code, 2);
  EXPECT_EQ(RunAprl("sweep --methods aprl --seeds 0 --dry-run --out " + dir.string()).exit_code, 2);
  EXPECT_EQ(RunAprl("sweep --methods aprl --seeds 0 --set agent.utdd=1 --out " + dir.string()).exit_code, 2);
  // a path to a preset names an existing file, but a method is a preset's name
  const CommandRun path = RunAprl("sweep --methods ../configs/aprl --seeds 0 --out " + dir.string());
  EXPECT_EQ(path.exit_code, 2);
  EXPECT_THAT(path.err, HasSubstr("'../configs/aprl' is not a preset name"));
  EXPECT_THAT(path.err, HasSubstr("choose from aprl, "));
  EXPECT_THAT(path.err, HasSubstr(", restricted, "));
  EXPECT_FALSE(fs::exists(dir));
  const CommandRun missing = RunAprl("sweep --status " + dir.string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("sweep.json"));
}

TEST(SweepCommandTest, SlurmDryRunOnlyWritesTheScript) {
  const fs::path dir = FreshDir("sweep_dry");
  const CommandRun run =
      RunAprl(TwoByTwo(dir, 120) + " --slurm --dry-run --threads-per-job 2 --time 00:30:00 --mem 2G");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string script = Read(dir / "sweep.sbatch");
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0-3"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --cpus-per-task=2"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --time=00:30:00"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --mem=2G"));
  EXPECT_FALSE((*ReadJsonFile(dir / "sweep.json")).contains("slurm_job"));
  EXPECT_FALSE(fs::exists(dir / "aprl_s0"));
}

// A private Slurm for one test; Stop() ends its daemons.
class SingleNodeSlurm {
 public:
  explicit SingleNodeSlurm(const fs::path& dir) : dir_(dir) {
    const std::string command = std::string(APRL_SOURCE_DIR) + "/tests/testing/slurm_single_node.sh start " +
                                dir.string() + " 2>" + (dir.string() + ".err");
    started_ = std::system(command.c_str()) == 0;
    if (started_) setenv("SLURM_CONF", (dir / "slurm.conf").c_str(), 1);
  }
  ~SingleNodeSlurm() {
    const std::string command =
        std::string(APRL_SOURCE_DIR) + "/tests/testing/slurm_single_node.sh stop " + dir_.string();
    std::system(command.c_str());
    unsetenv("SLURM_CONF");
  }
  bool started() const { return started_; }
  std::string why_not() const { return Read(dir_.string() + ".err"); }

 private:
  fs::path dir_;
  bool started_ = false;
};

TEST(SweepSlurmTest, JobArrayOnARealSingleNodeSlurmFinishesEveryRun) {
  SingleNodeSlurm slurm(FreshDir("slurm"));
  if (!slurm.started()) GTEST_SKIP() << "Slurm could not start here: " << slurm.why_not();
  const fs::path dir = FreshDir("sweep_slurm");
  const CommandRun submit = RunAprl(TwoByTwo(dir, 200) + " --slurm --time 00:10:00 --mem 500M");
  ASSERT_EQ(submit.exit_code, 0) << submit.err;
  std::smatch id;
  const std::string out = submit.out;
  ASSERT_TRUE(std::regex_search(out, id, std::regex(R"(submitted Slurm job (\d+))"))) << out;
  EXPECT_EQ((*ReadJsonFile(dir / "sweep.json"))["slurm_job"], id[1].str());

  CommandRun status;
  for (int i = 0; i < 600; ++i) {  // up to 5 min; the four tiny runs take seconds each
    status = RunAprl("sweep --status " + dir.string());
    if (status.out.find("4 of 4 runs finished") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  EXPECT_THAT(status.out, HasSubstr("4 of 4 runs finished")) << status.out;
  EXPECT_THAT(status.out, HasSubstr("Slurm job " + id[1].str()));
  EXPECT_EQ(RowsInState(status.out, "finished"), 4) << status.out;
  for (int task = 0; task < 4; ++task) {
    const fs::path log = dir / "logs" / ("slurm_" + id[1].str() + "_" + std::to_string(task) + ".log");
    EXPECT_THAT(Read(log), HasSubstr("run complete")) << log;
  }
}

}  // namespace
}  // namespace aprl
