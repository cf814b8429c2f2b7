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

struct CommandRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// `arguments` go through /bin/sh; stderr is kept in a file named after the running test.
inline CommandRun RunAprl(const std::string& arguments) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string err_path = ::testing::TempDir() + "/" + (test ? test->name() : "aprl") + "_stderr.txt";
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

}  // namespace aprl
