#include "aprl/train/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aprl/core/error.h"
#include "aprl/train/run_folder.h"
#include "testing/fresh_dir.h"

namespace aprl {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

SweepGrid TwoByTwo() {
  SweepGrid grid;
  grid.methods = {"aprl", "restricted"};
  grid.seeds = {0, 1};
  grid.steps = 300;
  grid.overrides = {"droq.utd=2"};
  grid.threads_per_job = 1;
  return grid;
}

TEST(ParseSeedsTest, RangesAndLists) {
  EXPECT_THAT(ParseSeeds("0-4"), ElementsAre(0, 1, 2, 3, 4));
  EXPECT_THAT(ParseSeeds("3"), ElementsAre(3));
  EXPECT_THAT(ParseSeeds("0-2,7,1"), ElementsAre(0, 1, 2, 7));
}

TEST(ParseSeedsTest, RejectsMalformed) {
  for (const char* bad : {"", "a", "1-", "-1", "3-1", "0,,2", "1.5"}) {
    EXPECT_THROW(ParseSeeds(bad), InputError) << bad;
  }
}

TEST(ParseMethodsTest, RejectsEmptyAndRepeated) {
  EXPECT_THAT(ParseMethods("aprl,no_reg"), ElementsAre("aprl", "no_reg"));
  EXPECT_THROW(ParseMethods("aprl,,no_reg"), InputError);
  EXPECT_THROW(ParseMethods("aprl,aprl"), InputError);
  EXPECT_THROW(ParseMethods("configs/aprl"), InputError);
  EXPECT_THROW(ParseMethods(".."), InputError);
  EXPECT_THAT(ParseMethods("aprl_crossq,no-reg2"), ElementsAre("aprl_crossq", "no-reg2"));
}

TEST(SweepTest, CreateExpandsTheGridIntoSweepJson) {
  const fs::path dir = FreshDir("sweep_create");
  const Sweep sweep = Sweep::Create(dir, TwoByTwo());
  ASSERT_EQ(sweep.runs().size(), 4u);
  EXPECT_EQ(sweep.runs()[0].name(), "aprl_s0");
  EXPECT_EQ(sweep.runs()[3].name(), "restricted_s1");
  EXPECT_EQ(sweep.RunFolder(1), dir / "aprl_s1");
  const auto j = ReadJsonFile(dir / kSweepFile);
  ASSERT_TRUE(j);
  EXPECT_EQ((*j)["runs"].size(), 4u);
  EXPECT_EQ((*j)["runs"][2]["name"], "restricted_s0");
  EXPECT_EQ((*j)["runs"][2]["state"], "pending");
  EXPECT_EQ((*j)["grid"]["steps"], 300);

  const Sweep reopened = Sweep::Open(dir);
  EXPECT_EQ(reopened.runs().size(), 4u);
  EXPECT_EQ(reopened.grid().overrides, TwoByTwo().overrides);
}

TEST(SweepTest, SameGridReopensAnotherGridIsRefused) {
  const fs::path dir = FreshDir("sweep_regrid");
  Sweep::Create(dir, TwoByTwo()).SetState(0, "finished", 0);
  EXPECT_EQ(Sweep::Create(dir, TwoByTwo()).runs()[0].state, "finished");
  SweepGrid other = TwoByTwo();
  other.steps = 400;
  try {
    Sweep::Create(dir, other);
    FAIL() << "another grid was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("another grid"));
  }
  EXPECT_EQ(Sweep::Open(dir).grid().steps, 300);  // sweep.json kept
}

TEST(SweepTest, BadMethodOrKeyFailsBeforeAnythingIsWritten) {
  const fs::path dir = FreshDir("sweep_bad");
  SweepGrid grid = TwoByTwo();
  grid.methods = {"aprl", "aprll"};
  try {
    Sweep::Create(dir, grid);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown method 'aprll'"));
    EXPECT_THAT(e.what(), HasSubstr("restricted"));  // lists the presets
  }
  grid = TwoByTwo();
  grid.overrides = {"agent.utdd=2"};
  EXPECT_THROW(Sweep::Create(dir, grid), InputError);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(SweepTest, TaskCommandTrainsAFreshRunAndResumesAStartedOne) {
  const fs::path dir = FreshDir("sweep_task");
  const Sweep sweep = Sweep::Create(dir, TwoByTwo());
  const std::vector<std::string> train = sweep.TaskCommand(2, "/bin/aprl");
  EXPECT_THAT(std::vector<std::string>(train.begin(), train.begin() + 2), ElementsAre("/bin/aprl", "train"));
  const std::string line = ::testing::PrintToString(train);
  EXPECT_THAT(line, HasSubstr("restricted.toml"));
  EXPECT_THAT(line, HasSubstr("\"--seed\", \"0\""));
  EXPECT_THAT(line, HasSubstr("\"--set\", \"agent.threads=1\""));
  EXPECT_THAT(line, HasSubstr("\"train.steps=300\""));
  EXPECT_THAT(line, HasSubstr("\"droq.utd=2\""));

  CreateRunFolder(sweep.RunFolder(2), LoadConfig({}, {}), false);
  EXPECT_THAT(sweep.TaskCommand(2, "/bin/aprl"),
              ElementsAre("/bin/aprl", "resume", "--run", sweep.RunFolder(2).string()));
}

TEST(SweepTest, OpenWithoutSweepJsonNamesTheFile) {
  try {
    Sweep::Open(FreshDir("sweep_none"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sweep.json"));
  }
}

}  // namespace
}  // namespace aprl
