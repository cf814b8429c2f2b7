// `aprl env-check` run as a user runs it: the built binary, its JSON output and its exit codes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace aprl {
namespace {

using ::testing::HasSubstr;

struct CommandRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

CommandRun RunAprl(const std::string& arguments) {
  const std::string err_path = testing::TempDir() + "/env_check_stderr.txt";
  const std::string command = std::string(APRL_BINARY) + " " + arguments + " 2>" + err_path;
  CommandRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::stringstream err;
  err << std::ifstream(err_path).rdbuf();
  run.err = err.str();
  return run;
}

TEST(EnvCheckCommandTest, JsonReportsAStandingRobot) {
  const CommandRun run = RunAprl("env-check --json --seconds 2 --timing-steps 200");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("obs_dim"), 59);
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
  EXPECT_EQ(j.at("reward_terms"),
            nlohmann::json(
                {"velocity", "pose", "smooth_torque", "roll_rate", "pitch_rate", "yaw_change", "action_cost"}));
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
  EXPECT_THAT(run.err, HasSubstr("'agent.utd'"));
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
