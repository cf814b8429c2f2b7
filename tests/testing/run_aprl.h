// Runs the built `aprl` binary as a user does (APRL_BINARY, set by tests/CMakeLists.txt) and captures its
// exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace aprl {

// What every small run shares: small dynamics model and buffer, the 5 ms physics step, short evaluations.
#define APRL_SMALL_RUN_COMMON                                                                         \
  " --set 'agent.dynamics_hidden=[32,32]' --set agent.replay_capacity=1000"                           \
  " --set sim.physics_dt=0.005 --set train.start_training=40 --set train.checkpoint_every=60"         \
  " --set train.log_every=20 --set train.eval_seconds=0 --set eval.episodes=2 --set eval.seconds=0.5" \
  " --set eval.max_seconds=1"

// Small layers, utd 2, the 5 ms physics step, short evaluations: seconds per command (DroQ).
inline constexpr char kSmallRun[] =
    " --set droq.utd=2 --set droq.batch_size=32 --set 'droq.actor_hidden=[32,32]'"
    " --set 'droq.critic_hidden=[32,32]'" APRL_SMALL_RUN_COMMON;
// The same with CrossQ (its utd 1), for a --config whose agent.algorithm is crossq.
inline constexpr char kSmallCrossqRun[] =
    " --set crossq.batch_size=32 --set 'crossq.actor_hidden=[32,32]' --set 'crossq.critic_hidden=[32,32]'"
    " --set crossq.renorm_warmup=50" APRL_SMALL_RUN_COMMON;

struct CommandRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// `arguments` go through /bin/sh; stderr is kept in a file named after the running test. `environment`
// ("NAME=value ...") is set for the command only.
inline CommandRun RunAprl(const std::string& arguments, const std::string& environment = "") {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string err_path = ::testing::TempDir() + "/" + (test ? test->name() : "aprl") + "_stderr.txt";
  const std::string command =
      environment + " " + std::string(APRL_BINARY) + " " + arguments + " 2>" + err_path;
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

}  // namespace aprl
