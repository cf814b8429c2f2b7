#include "aprl/train/checkpoint_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "aprl/core/atomic_file.h"
#include "aprl/core/checksum.h"
#include "aprl/core/error.h"

namespace aprl {
namespace {

namespace fs = std::filesystem;

constexpr char kFormat[] = "aprl-checkpoint-1";
constexpr char kManifest[] = "manifest.json";
constexpr char kStepPrefix[] = "step_";
// Everything Save leaves behind when interrupted starts with this, so List never mistakes it for a
// checkpoint.
constexpr char kTemporaryPrefix[] = ".tmp_";
constexpr char kAsidePrefix[] = ".tmp_old_";

// std::strerror is not thread-safe; the category message is.
std::string ErrorText(int error_number) { return std::generic_category().message(error_number); }

[[noreturn]] void ThrowIo(const fs::path& file, const std::string& what, const std::string& reason) {
  throw std::runtime_error("cannot save checkpoint: " + file.string() + ": " + what + " failed: " + reason);
}

// Zero-padded so that names sort like steps in a plain `ls`.
std::string StepName(int64_t step) {
  char digits[32];
  std::snprintf(digits, sizeof(digits), "%010lld", static_cast<long long>(step));
  return std::string(kStepPrefix) + digits;
}

std::optional<int64_t> ParseStepName(const std::string& name) {
  const size_t prefix = sizeof(kStepPrefix) - 1;
  if (name.size() <= prefix || name.compare(0, prefix, kStepPrefix) != 0) return std::nullopt;
  int64_t step = 0;
  const char* first = name.data() + prefix;
  const char* last = name.data() + name.size();
  if (*first < '0' || *first > '9') return std::nullopt;  // from_chars would accept a sign
  const auto [end, ec] = std::from_chars(first, last, step);
  if (ec != std::errc() || end != last) return std::nullopt;
  return step;
}

// A trailing separator ("step_0000000010/") leaves an empty filename; the folder's name is the one before.
std::string FolderName(const fs::path& folder) {
  const fs::path normal = folder.lexically_normal();
  return normal.has_filename() ? normal.filename().string() : normal.parent_path().filename().string();
}

// Returns 0 or the errno of the failing call.
int SyncPath(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (directory ? O_DIRECTORY : 0));
  if (fd < 0) return errno;
  int result = 0;
  if (::fsync(fd) != 0) result = errno;
  ::close(fd);
  return result;
}

void SyncDirectoryOrThrow(const fs::path& directory) {
  if (const int error_number = SyncPath(directory, true); error_number != 0) {
    ThrowIo(directory, "fsync of the folder", ErrorText(error_number));
  }
}

struct Digest {
  uint64_t bytes = 0;
  uint32_t crc32c = 0;
};

// Reads `path` once for its size and checksum; with `sync`, also fsyncs it, because the write callback may
// have left its data in the page cache. Returns 0 or an errno, with the failing call in *what.
int DigestFile(const fs::path& path, bool sync, Digest* digest, const char** what) {
  *digest = Digest{};
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    *what = "open";
    return errno;
  }
  std::vector<char> buffer(1 << 20);
  int result = 0;
  while (true) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      *what = "read";
      result = errno;
      break;
    }
    if (n == 0) break;
    digest->crc32c = crc32c::Update(digest->crc32c, buffer.data(), static_cast<size_t>(n));
    digest->bytes += static_cast<uint64_t>(n);
  }
  if (result == 0 && sync && ::fsync(fd) != 0) {
    *what = "fsync";
    result = errno;
  }
  ::close(fd);
  return result;
}

// Why `checkpoint` does not check out ("<file> <reason>"), or nullopt when it does.
std::optional<std::string> Problem(const fs::path& checkpoint) {
  std::error_code ec;
  if (!fs::is_directory(checkpoint, ec)) return std::string("folder missing");
  std::ifstream in(checkpoint / kManifest, std::ios::binary);
  if (!in) return std::string(kManifest) + " missing";
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json manifest;
  std::map<std::string, Digest> expected;
  try {
    manifest = nlohmann::json::parse(text.str());
    const auto& format = manifest.at("format");
    if (!format.is_string() || format.get<std::string>() != kFormat) {
      return std::string(kManifest) + " has format " + format.dump() + ", expected \"" + kFormat + "\"";
    }
    const auto& step = manifest.at("step");
    const std::optional<int64_t> named = ParseStepName(FolderName(checkpoint));
    if (!step.is_number_integer()) return std::string(kManifest) + " step is not an integer";
    // A folder renamed by hand would otherwise resume with the wrong step count.
    if (named && step.get<int64_t>() != *named) {
      return std::string(kManifest) + " says step " + step.dump() + " but the folder is " +
             FolderName(checkpoint);
    }
    for (const auto& [name, info] : manifest.at("files").items()) {
      // Names come from a file on disk: refuse anything that would reach outside the folder.
      if (name.empty() || name == "." || name == ".." || name == kManifest ||
          name.find('/') != std::string::npos) {
        return std::string(kManifest) + " lists an invalid file name \"" + name + "\"";
      }
      const auto& bytes = info.at("bytes");
      const auto& crc = info.at("crc32c");
      if (!bytes.is_number_unsigned() || !crc.is_number_unsigned() || crc.get<uint64_t>() > UINT32_MAX) {
        return std::string(kManifest) + " entry for " + name + " needs unsigned \"bytes\" and \"crc32c\"";
      }
      expected[name] = Digest{bytes.get<uint64_t>(), static_cast<uint32_t>(crc.get<uint64_t>())};
    }
  } catch (const nlohmann::json::exception& e) {
    return std::string(kManifest) + " unreadable (" + e.what() + ")";
  }
  for (const auto& [name, want] : expected) {
    const fs::path file = checkpoint / name;
    if (!fs::is_regular_file(file, ec)) return name + " missing";
    Digest got;
    const char* what = "";
    if (const int error_number = DigestFile(file, false, &got, &what); error_number != 0) {
      return name + " unreadable (" + what + ": " + ErrorText(error_number) + ")";
    }
    if (got.bytes < want.bytes) {
      return name + " truncated (" + std::to_string(got.bytes) + " of " + std::to_string(want.bytes) +
             " bytes)";
    }
    if (got.bytes > want.bytes) {
      return name + " size mismatch (" + std::to_string(got.bytes) + " bytes, manifest says " +
             std::to_string(want.bytes) + ")";
    }
    if (got.crc32c != want.crc32c) return name + " checksum mismatch";
  }
  return std::nullopt;
}

// Removes `folder` so that it disappears in one step: a crash half-way through remove_all must not leave a
// half-deleted checkpoint under a step_ name, where it would look like a damaged one.
void RemoveCheckpointFolder(const fs::path& dir, const fs::path& folder) {
  const fs::path doomed = dir / (std::string(kTemporaryPrefix) + "del_" + folder.filename().string() + "_" +
                                 std::to_string(::getpid()));
  std::error_code ec;
  fs::rename(folder, doomed, ec);
  if (ec) ThrowIo(folder, "rename before removal", ec.message());
  fs::remove_all(doomed, ec);
  if (ec) ThrowIo(doomed, "removal", ec.message());
}

// Clears what an interrupted Save left behind. A checkpoint moved aside to be replaced, whose replacement
// never arrived, is moved back: it was complete, and otherwise that step would be lost.
void RemoveLeftovers(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> leftovers;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().filename().string().rfind(kTemporaryPrefix, 0) == 0) leftovers.push_back(entry.path());
  }
  if (ec) ThrowIo(dir, "listing", ec.message());
  for (const fs::path& leftover : leftovers) {
    const std::string name = leftover.filename().string();
    if (name.rfind(kAsidePrefix, 0) == 0) {
      const std::string rest = name.substr(sizeof(kAsidePrefix) - 1);  // step_<k>_<pid>
      const std::string original = rest.substr(0, rest.rfind('_'));
      if (ParseStepName(original) && !fs::exists(dir / original, ec)) {
        fs::rename(leftover, dir / original, ec);
        if (ec) ThrowIo(leftover, "rename back", ec.message());
        continue;
      }
    }
    fs::remove_all(leftover, ec);
    if (ec) ThrowIo(leftover, "removal of a leftover", ec.message());
  }
}

// Records every file the callback wrote; anything else in the folder would escape the checksums.
nlohmann::json DescribeFiles(const fs::path& folder) {
  std::map<std::string, Digest> digests;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || entry.is_symlink(ec)) {
      throw std::runtime_error("cannot save checkpoint: " + entry.path().string() +
                               " is not a regular file; a checkpoint holds plain files only");
    }
    if (name == kManifest) {
      throw std::runtime_error("cannot save checkpoint: the writer created " + entry.path().string() +
                               ", a name the store reserves for itself");
    }
    Digest digest;
    const char* what = "";
    if (const int error_number = DigestFile(entry.path(), true, &digest, &what); error_number != 0) {
      ThrowIo(entry.path(), what, ErrorText(error_number));
    }
    digests[name] = digest;
  }
  if (ec) ThrowIo(folder, "listing", ec.message());
  nlohmann::json files = nlohmann::json::object();
  for (const auto& [name, digest] : digests)
    files[name] = {{"bytes", digest.bytes}, {"crc32c", digest.crc32c}};
  return files;
}

// Moves the complete folder `from` to `to`, replacing a checkpoint already there without a moment in which
// neither the old nor the new one exists under some name.
void Publish(const fs::path& dir, const fs::path& from, const fs::path& to) {
  std::error_code ec;
  const bool replacing = fs::exists(to, ec);
  const fs::path aside =
      dir / (std::string(kAsidePrefix) + to.filename().string() + "_" + std::to_string(::getpid()));
  if (replacing) {
    fs::remove_all(aside, ec);
    fs::rename(to, aside, ec);
    if (ec) ThrowIo(to, "rename aside", ec.message());
  }
  fs::rename(from, to, ec);
  if (ec) {
    const std::string reason = ec.message();
    if (replacing) fs::rename(aside, to, ec);  // put the old one back
    ThrowIo(from, "rename to " + to.string(), reason);
  }
  SyncDirectoryOrThrow(dir);
  if (replacing) {
    fs::remove_all(aside, ec);
    if (ec) ThrowIo(aside, "removal of the replaced checkpoint", ec.message());
  }
}

}  // namespace

CheckpointStore::CheckpointStore(const fs::path& run_dir, int keep)
    : dir_(run_dir / "checkpoints"), keep_(keep) {
  if (keep < 1)
    throw std::invalid_argument("CheckpointStore: keep must be at least 1, got " + std::to_string(keep));
}

fs::path CheckpointStore::Save(int64_t step, const std::function<void(const fs::path&)>& write) {
  if (step < 0) throw std::invalid_argument("CheckpointStore::Save: negative step " + std::to_string(step));
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) {
    fs::create_directories(dir_, ec);
    if (ec) ThrowIo(dir_, "creating the folder", ec.message());
    SyncDirectoryOrThrow(dir_.parent_path());
  }
  RemoveLeftovers(dir_);

  const fs::path temporary = dir_ / (std::string(kTemporaryPrefix) + "step_" + std::to_string(step) + "_" +
                                     std::to_string(::getpid()));
  const fs::path final_path = dir_ / StepName(step);
  fs::create_directory(temporary, ec);
  if (ec) ThrowIo(temporary, "creating the folder", ec.message());
  try {
    write(temporary);
    const nlohmann::json manifest = {
        {"format", kFormat}, {"step", step}, {"files", DescribeFiles(temporary)}};
    const std::string text = manifest.dump(2) + "\n";
    // Last, so a folder with a manifest is a folder whose files are complete; this also fsyncs the folder.
    WriteFileAtomically(temporary / kManifest, text);
    Publish(dir_, temporary, final_path);
  } catch (...) {
    fs::remove_all(temporary, ec);
    throw;
  }

  // Checkpoints beyond the one just saved come from a future this run abandoned when it resumed from an
  // earlier step; left in place, the next resume would jump back into that other history.
  std::vector<fs::path> checkpoints = List();
  bool removed = false;
  for (const fs::path& checkpoint : checkpoints) {
    if (StepOf(checkpoint) > step) {
      RemoveCheckpointFolder(dir_, checkpoint);
      removed = true;
    }
  }
  std::erase_if(checkpoints, [step](const fs::path& p) { return StepOf(p) > step; });
  for (size_t i = 0; i + static_cast<size_t>(keep_) < checkpoints.size(); ++i) {
    RemoveCheckpointFolder(dir_, checkpoints[i]);
    removed = true;
  }
  if (removed) SyncDirectoryOrThrow(dir_);
  return final_path;
}

std::optional<fs::path> CheckpointStore::LatestValid(
    const std::function<void(const std::string&)>& warn) const {
  const std::vector<fs::path> checkpoints = List();
  for (auto it = checkpoints.rbegin(); it != checkpoints.rend(); ++it) {
    const std::optional<std::string> problem = Problem(*it);
    if (!problem) return *it;
    if (warn) warn("refusing checkpoint " + it->string() + ": " + *problem + "; trying the previous one");
  }
  return std::nullopt;
}

void CheckpointStore::Verify(const fs::path& checkpoint) {
  if (const std::optional<std::string> problem = Problem(checkpoint)) {
    throw InputError("checkpoint " + checkpoint.string() + ": " + *problem);
  }
}

int64_t CheckpointStore::StepOf(const fs::path& checkpoint) {
  const std::optional<int64_t> step = ParseStepName(FolderName(checkpoint));
  if (!step) {
    throw InputError("checkpoint " + checkpoint.string() + ": the folder name is not step_<number>");
  }
  return *step;
}

std::vector<fs::path> CheckpointStore::List() const {
  std::vector<std::pair<int64_t, fs::path>> found;
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) return {};
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::optional<int64_t> step = ParseStepName(entry.path().filename().string());
    if (step && entry.is_directory(ec)) found.emplace_back(*step, entry.path());
  }
  if (ec) throw std::runtime_error("cannot list checkpoints in " + dir_.string() + ": " + ec.message());
  // By number, not by name: a step past 10 digits would otherwise sort before shorter names.
  std::sort(found.begin(), found.end());
  std::vector<fs::path> result;
  result.reserve(found.size());
  for (auto& [step, path] : found) result.push_back(std::move(path));
  return result;
}

}  // namespace aprl
