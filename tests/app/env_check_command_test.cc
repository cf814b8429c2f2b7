// `aprl env-check` run as a user runs it: the built binary, its JSON output and its exit codes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "testing/run_aprl.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;

TEST(EnvCheckCommandTest, JsonReportsAStandingRobot) {
  const CommandRun run = RunAprl("env-check --json --seconds 2 --timing-steps 200");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("obs_dim"), 61);  // 59 of the released task + heading error and yaw rate (task.hold_heading)
  EXPECT_EQ(j.at("action_dim"), 12);
  EXPECT_NEAR(j.at("total_mass_kg").get<double>(), 11.985904, 1e-3);
  const double height = j.at("trunk_height_m");
  EXPECT_GE(height, 0.20);
  EXPECT_LE(height, 0.32);
  EXPECT_TRUE(j.at("upright").get<bool>());
  EXPECT_TRUE(j.at("stands").get<bool>());
  EXPECT_LT(j.at("max_abs_roll_deg").get<double>(), 30.0);
  EXPECT_LT(j.at("max_abs_pitch_deg").get<double>(), 30.0);
  EXPECT_GT(j.at("realtime_factor").get<double>(), 0.0);
  EXPECT_EQ(j.at("reward_terms"), nlohmann::json({"velocity", "pose", "smooth_torque", "roll_rate",
                                                  "pitch_rate", "yaw_change", "action_cost"}));
}

TEST(EnvCheckCommandTest, SummaryWithoutJson) {
  const CommandRun run = RunAprl("env-check --seconds 1 --timing-steps 20");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("the robot stands"));
  EXPECT_THAT(run.out, HasSubstr("trunk height"));
}

TEST(EnvCheckCommandTest, RobotThatCannotStandExitsOne) {
  // PD gains far too weak to carry the body: the trunk sinks to the ground.
  const CommandRun run = RunAprl("env-check --json --seconds 2 --timing-steps 20 --set robot.kp=0.5");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("does not stand"));
  EXPECT_FALSE(nlohmann::json::parse(run.out).at("stands").get<bool>());
}

TEST(EnvCheckCommandTest, UnknownKeyExitsTwoAndNamesClosestKey) {
  const CommandRun run = RunAprl("env-check --json --set agent.utdd=3");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("'droq.utd'"));
}

TEST(EnvCheckCommandTest, OutOfRangeValueExitsTwoAndNamesRange) {
  const CommandRun run = RunAprl("env-check --json --set task.action_range=2");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("task.action_range"));
  EXPECT_THAT(run.err, HasSubstr("[0.01, 1.0]"));
}

TEST(EnvCheckCommandTest, BadOptionExitsTwo) {
  EXPECT_EQ(RunAprl("env-check --seconds -1").exit_code, 2);
  EXPECT_EQ(RunAprl("env-check --config /nonexistent/x.toml").exit_code, 2);
}

}  // namespace
}  // namespace aprl
