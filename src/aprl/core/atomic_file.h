// Writes a file so that readers see either the old complete file or the new complete one, never a part:
// data goes to `path.tmp.<pid>`, is fsynced, renamed over `path`, and the directory is fsynced.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>

namespace aprl {

// Streams the new content of one file; Commit() makes it visible under the final path. Destroying a writer
// that was not committed (an exception on the way, a crash) removes the temporary and keeps the old file.
// Every failure throws std::runtime_error naming the file and the errno text, after removing the temporary.
class AtomicFileWriter {
 public:
  // Creates (truncating) the temporary next to `path`, so the final rename stays within one file system.
  explicit AtomicFileWriter(const std::filesystem::path& path);
  ~AtomicFileWriter();

  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  // Appends n bytes; retries short writes.
  void Write(const void* data, size_t n);
  void Write(std::span<const std::byte> bytes) { Write(bytes.data(), bytes.size()); }

  // fsync, close, rename over the final path, fsync the directory. No writes are allowed afterwards.
  void Commit();

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temporary_path() const { return temporary_path_; }

 private:
  void WriteAll(const void* data, size_t n);
  // Closes and unlinks the temporary, then throws for `what` with the saved errno text.
  [[noreturn]] void Fail(const char* what, int error_number);
  void Discard() noexcept;

  std::filesystem::path path_;
  std::filesystem::path temporary_path_;
  int fd_ = -1;
  bool committed_ = false;
};

// Replaces the content of `path` with `bytes` in one atomic step.
void WriteFileAtomically(const std::filesystem::path& path, std::span<const std::byte> bytes);
// The same for text.
inline void WriteFileAtomically(const std::filesystem::path& path, std::string_view text) {
  WriteFileAtomically(path, std::as_bytes(std::span(text.data(), text.size())));
}

}  // namespace aprl
