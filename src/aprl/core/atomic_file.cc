#include "aprl/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>
#include <system_error>

#include "aprl/core/fault_injection.h"

namespace aprl {
namespace {

// std::strerror is not thread-safe; the category message is.
std::string ErrorText(int error_number) { return std::generic_category().message(error_number); }

// Without syncing the directory, the rename itself may be lost on power failure even though the data is safe.
// Returns 0 or the errno of the failing call.
int SyncDirectory(const std::filesystem::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return errno;
  int result = 0;
  if (::fsync(fd) != 0) result = errno;
  ::close(fd);
  return result;
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(const std::filesystem::path& path)
    : path_(path), temporary_path_(path.string() + ".tmp." + std::to_string(::getpid())) {
  fd_ = ::open(temporary_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int error_number = errno;
    throw std::runtime_error("cannot write " + path_.string() + ": creating " + temporary_path_.string() +
                             " failed: " + ErrorText(error_number));
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_) Discard();
}

void AtomicFileWriter::Discard() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (!committed_) ::unlink(temporary_path_.c_str());
}

void AtomicFileWriter::Fail(const char* what, int error_number) {
  Discard();
  throw std::runtime_error("cannot write " + path_.string() + ": " + what +
                           " failed: " + ErrorText(error_number));
}

void AtomicFileWriter::Write(const void* data, size_t n) {
  if (fd_ < 0) throw std::logic_error("AtomicFileWriter::Write after Commit or failure: " + path_.string());
  // The tests' crash or full disk comes half-way through the file (core/fault_injection.h).
  if (const Fault fault = FaultAt("write:" + path_.filename().string());
      fault == Fault::kKill || fault == Fault::kFail) {
    WriteAll(data, n / 2);
    if (fault == Fault::kKill) CrashNow();
    Fail("write", ENOSPC);
  }
  WriteAll(data, n);
}

void AtomicFileWriter::WriteAll(const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t written = ::write(fd_, p, n);
    if (written < 0) {
      if (errno == EINTR) continue;
      Fail("write", errno);
    }
    p += written;
    n -= static_cast<size_t>(written);
  }
}

void AtomicFileWriter::Commit() {
  if (fd_ < 0) throw std::logic_error("AtomicFileWriter::Commit twice or after failure: " + path_.string());
  // The data must be on disk before the rename publishes it, or a crash could leave an empty file in place.
  if (::fsync(fd_) != 0) Fail("fsync", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) Fail("close", errno);
  if (::rename(temporary_path_.c_str(), path_.c_str()) != 0) Fail("rename", errno);
  committed_ = true;
  const std::filesystem::path directory = path_.has_parent_path() ? path_.parent_path() : ".";
  if (const int error_number = SyncDirectory(directory); error_number != 0) {
    throw std::runtime_error("cannot write " + path_.string() + ": fsync of directory " + directory.string() +
                             " failed after the rename: " + ErrorText(error_number));
  }
}

void WriteFileAtomically(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  AtomicFileWriter writer(path);
  writer.Write(bytes);
  writer.Commit();
}

}  // namespace aprl
