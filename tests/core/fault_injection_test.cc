#include "aprl/core/fault_injection.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "aprl/core/atomic_file.h"

namespace aprl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class FaultInjectionTest : public ::testing::Test {
 protected:
  void TearDown() override { unsetenv(kFaultVariable); }
  static void Ask(const char* fault) { setenv(kFaultVariable, fault, 1); }
};

TEST_F(FaultInjectionTest, OnlyTheNamedPointFaults) {
  EXPECT_EQ(FaultAt("step:3"), Fault::kNone);  // unset
  Ask("fail@step:3");
  EXPECT_EQ(FaultAt("step:3"), Fault::kFail);
  EXPECT_EQ(FaultAt("step:30"), Fault::kNone);
  EXPECT_EQ(FaultAt("step"), Fault::kNone);
  Ask("kill@final");
  EXPECT_EQ(FaultAt("final"), Fault::kKill);
  Ask("sleep@final");  // not an action
  EXPECT_EQ(FaultAt("final"), Fault::kNone);
  Ask("final");
  EXPECT_EQ(FaultAt("final"), Fault::kNone);
}

TEST_F(FaultInjectionTest, FaultPointThrowsAsAFullDiskOrDiesAsACrash) {
  Ask("fail@summary");
  try {
    FaultPoint("summary");
    FAIL() << "no failure";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("summary: No space left on device"));
  }
  EXPECT_NO_THROW(FaultPoint("final"));
  EXPECT_EXIT(
      {
        Ask("kill@final");
        FaultPoint("final");
      },
      ::testing::KilledBySignal(SIGKILL), "");
}

TEST_F(FaultInjectionTest, AFailedWriteKeepsTheOldFileAndAKilledOneLeavesOnlyItsTemporary) {
  const fs::path dir = fs::path(::testing::TempDir()) / "fault_injection_write";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "summary.json";
  WriteFileAtomically(file, std::string("old"));
  Ask("fail@write:summary.json");
  EXPECT_THROW(WriteFileAtomically(file, std::string("new content")), std::runtime_error);
  WriteFileAtomically(dir / "other.json", std::string("other"));  // another name writes as usual
  auto read = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(read(file), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), {}), 2);  // no temporary left
  EXPECT_EXIT(
      {
        Ask("kill@write:summary.json");
        WriteFileAtomically(file, std::string("new content"));
      },
      ::testing::KilledBySignal(SIGKILL), "");
  EXPECT_EQ(read(file), "old");
  int temporaries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().starts_with("summary.json.tmp.")) {
      ++temporaries;
      EXPECT_EQ(read(e.path()), "new c");  // half of the bytes
    }
  }
  EXPECT_EQ(temporaries, 1);
}

}  // namespace
}  // namespace aprl
