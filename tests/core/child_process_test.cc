#include "aprl/core/child_process.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

namespace aprl {
namespace {

namespace fs = std::filesystem;

fs::path Log(const std::string& name) {
  const fs::path path = fs::path(::testing::TempDir()) / name;
  fs::remove(path);
  return path;
}

std::string Read(const fs::path& path) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

TEST(ChildProcessTest, ExitCodeAndOutputInTheLog) {
  const fs::path log = Log("child_exit.log");
  ChildProcess child({"/bin/sh", "-c", "echo out; echo err >&2; exit 3"}, log);
  EXPECT_EQ(child.Wait(), 3);
  EXPECT_EQ(child.Poll(), 3);
  EXPECT_EQ(Read(log), "out\nerr\n");
}

TEST(ChildProcessTest, LogIsAppendedAcrossStarts) {
  const fs::path log = Log("child_append.log");
  ChildProcess({"/bin/echo", "first"}, log).Wait();
  ChildProcess({"/bin/echo", "second"}, log).Wait();
  EXPECT_EQ(Read(log), "first\nsecond\n");
}

TEST(ChildProcessTest, PollWhileRunningThenTerminate) {
  const fs::path log = Log("child_term.log");
  ChildProcess child(
      {"/bin/sh", "-c", "trap 'echo stopping; exit 130' TERM; while true; do sleep 0.05; done"}, log);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(child.Poll().has_value());
  child.Terminate();
  EXPECT_EQ(child.Wait(), 130);
  EXPECT_EQ(Read(log), "stopping\n");
}

TEST(ChildProcessTest, MissingProgramExits127) {
  const fs::path log = Log("child_missing.log");
  ChildProcess child({"/nonexistent/program"}, log);
  EXPECT_EQ(child.Wait(), 127);
  EXPECT_NE(Read(log).find("cannot start /nonexistent/program"), std::string::npos);
}

}  // namespace
}  // namespace aprl
