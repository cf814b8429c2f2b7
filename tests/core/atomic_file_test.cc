#include "aprl/core/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace aprl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::span<const std::byte> Bytes(const std::string& text) { return std::as_bytes(std::span(text)); }

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("aprl_atomic_file_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Only the files a test expects: no temporaries left behind.
  int FileCount() const { return static_cast<int>(std::distance(fs::directory_iterator(dir_), {})); }

  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesNewFile) {
  const fs::path path = dir_ / "a.bin";
  WriteFileAtomically(path, Bytes("hello"));
  EXPECT_EQ(ReadText(path), "hello");
  EXPECT_EQ(FileCount(), 1);
}

TEST_F(AtomicFileTest, ReplacesExistingFileAndLeavesNoTemporary) {
  const fs::path path = dir_ / "a.bin";
  WriteFileAtomically(path, Bytes("old content that is longer"));
  WriteFileAtomically(path, Bytes("new"));
  EXPECT_EQ(ReadText(path), "new");
  EXPECT_EQ(FileCount(), 1);
}

TEST_F(AtomicFileTest, StreamedWritesConcatenate) {
  const fs::path path = dir_ / "a.bin";
  AtomicFileWriter writer(path);
  EXPECT_EQ(writer.temporary_path(), fs::path(path.string() + ".tmp." + std::to_string(::getpid())));
  writer.Write("abc", 3);
  writer.Write(Bytes("def"));
  writer.Write(nullptr, 0);
  // Until the commit, readers still see no file (or the old one).
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(writer.temporary_path()));
  writer.Commit();
  EXPECT_EQ(ReadText(path), "abcdef");
  EXPECT_FALSE(fs::exists(writer.temporary_path()));
}

TEST_F(AtomicFileTest, AbandonedWriteKeepsOldFileAndRemovesTemporary) {
  const fs::path path = dir_ / "a.bin";
  WriteFileAtomically(path, Bytes("good"));
  try {
    AtomicFileWriter writer(path);
    writer.Write(Bytes("half a fi"));
    throw std::runtime_error("simulated failure in the middle of a save");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(ReadText(path), "good");
  EXPECT_EQ(FileCount(), 1);
}

TEST_F(AtomicFileTest, MissingDirectoryThrowsNamingTheFileAndErrno) {
  const fs::path path = dir_ / "no_such_dir" / "a.bin";
  try {
    WriteFileAtomically(path, Bytes("x"));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("No such file or directory"));
  }
}

TEST_F(AtomicFileTest, FailedRenameRemovesTemporaryAndKeepsTarget) {
  // A non-empty directory cannot be replaced by a file: the rename fails after all data was written.
  const fs::path path = dir_ / "target";
  fs::create_directories(path / "child");
  try {
    WriteFileAtomically(path, Bytes("data"));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("rename"));
  }
  EXPECT_TRUE(fs::is_directory(path / "child"));
  EXPECT_EQ(FileCount(), 1);
}

TEST_F(AtomicFileTest, RelativePathInCurrentDirectory) {
  const fs::path previous = fs::current_path();
  fs::current_path(dir_);
  WriteFileAtomically("relative.bin", Bytes("rel"));
  fs::current_path(previous);
  EXPECT_EQ(ReadText(dir_ / "relative.bin"), "rel");
}

TEST_F(AtomicFileTest, WriteAfterCommitIsAProgrammingError) {
  AtomicFileWriter writer(dir_ / "a.bin");
  writer.Commit();
  EXPECT_THROW(writer.Write("x", 1), std::logic_error);
  EXPECT_THROW(writer.Commit(), std::logic_error);
}

}  // namespace
}  // namespace aprl
