// `aprl emulate-go1` as a user starts it: it serves, prints its counters, and refuses bad fault values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "testing/run_aprl.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;

TEST(EmulateGo1CommandTest, ServesForTheGivenTimeAndReportsItsCounters) {
  const CommandRun run = RunAprl("emulate-go1 --port 0 --seconds 0.3 --loss 0.1 --scenario mattress");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("emulated Go1 on UDP port"));
  EXPECT_THAT(run.out, HasSubstr("0 commands (0 refused)"));  // nobody commanded it
}

TEST(EmulateGo1CommandTest, BadFaultValuesExitTwo) {
  EXPECT_EQ(RunAprl("emulate-go1 --port 0 --seconds 0.1 --loss 1.5").exit_code, 2);
  EXPECT_EQ(RunAprl("emulate-go1 --port 0 --seconds 0.1 --hot-joint 12").exit_code, 2);
  EXPECT_EQ(RunAprl("emulate-go1 --port 0 --seconds 0.1 --set sim.physics_dtt=0.001").exit_code, 2);
}

}  // namespace
}  // namespace aprl
