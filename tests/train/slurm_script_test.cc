#include "aprl/train/slurm_script.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aprl/core/error.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

Sweep ThreeRuns(const std::string& name, int threads) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  SweepGrid grid;
  grid.methods = {"aprl", "no_reg", "restricted"};
  grid.seeds = {4};
  grid.threads_per_job = threads;
  return Sweep::Create(dir, grid);
}

TEST(SlurmScriptTest, OneArrayTaskPerRunThatResumesItsRun) {
  const Sweep sweep = ThreeRuns("slurm_script", 2);
  SlurmSettings settings;
  settings.time = "1-02:00:00";
  settings.memory = "6G";
  settings.partition = "gpu";
  settings.binary = "/opt/aprl/bin/aprl";
  const std::string script = SlurmScript(sweep, settings);
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0-2\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --cpus-per-task=2\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --time=1-02:00:00\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --mem=6G\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --partition=gpu\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --requeue\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --open-mode=append\n"));
  EXPECT_THAT(script, HasSubstr("exec '/opt/aprl/bin/aprl' sweep --out '" +
                                fs::absolute(sweep.dir()).string() + "' --task \"$SLURM_ARRAY_TASK_ID\""));
}

TEST(SlurmScriptTest, NoPartitionLineByDefaultAndScriptIsExecutable) {
  const Sweep sweep = ThreeRuns("slurm_script_default", 1);
  SlurmSettings settings;
  settings.binary = "aprl";
  const fs::path path = WriteSlurmScript(sweep, settings);
  EXPECT_EQ(path, sweep.dir() / kSlurmScriptFile);
  EXPECT_NE(fs::status(path).permissions() & fs::perms::owner_exec, fs::perms::none);
  EXPECT_THAT(SlurmScript(sweep, settings), ::testing::Not(HasSubstr("--partition")));
}

TEST(SlurmScriptTest, MalformedTimeOrMemoryIsRefused) {
  const Sweep sweep = ThreeRuns("slurm_script_bad", 1);
  SlurmSettings settings;
  settings.time = "four hours";
  EXPECT_THROW(WriteSlurmScript(sweep, settings), InputError);
  settings = SlurmSettings{};
  settings.memory = "4 GB";
  EXPECT_THROW(WriteSlurmScript(sweep, settings), InputError);
  EXPECT_FALSE(fs::exists(sweep.dir() / kSlurmScriptFile));
}

}  // namespace
}  // namespace aprl
