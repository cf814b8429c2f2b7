#include "aprl/core/folder_manifest.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "aprl/core/atomic_file.h"
#include "aprl/core/checksum.h"

namespace aprl {
namespace {

namespace fs = std::filesystem;

// std::strerror is not thread-safe; the category message is.
std::string ErrorText(int error_number) { return std::generic_category().message(error_number); }

[[noreturn]] void ThrowIo(const std::string& what, const fs::path& file, const std::string& call,
                          const std::string& reason) {
  throw std::runtime_error("cannot save " + what + ": " + file.string() + ": " + call + " failed: " + reason);
}

struct Digest {
  uint64_t bytes = 0;
  uint32_t crc32c = 0;
};

// Reads `path` once for its size and checksum; with `sync`, also fsyncs it, because the writer may have
// left its data in the page cache. Returns 0 or an errno, with the failing call in *call.
int DigestFile(const fs::path& path, bool sync, Digest* digest, const char** call) {
  *digest = Digest{};
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    *call = "open";
    return errno;
  }
  std::vector<char> buffer(1 << 20);
  int result = 0;
  while (true) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      *call = "read";
      result = errno;
      break;
    }
    if (n == 0) break;
    digest->crc32c = crc32c::Update(digest->crc32c, buffer.data(), static_cast<size_t>(n));
    digest->bytes += static_cast<uint64_t>(n);
  }
  if (result == 0 && sync && ::fsync(fd) != 0) {
    *call = "fsync";
    result = errno;
  }
  ::close(fd);
  return result;
}

// Records every file the writer made; anything else in the folder would escape the checksums.
nlohmann::json DescribeFiles(const fs::path& folder, const std::string& what) {
  std::map<std::string, Digest> digests;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || entry.is_symlink(ec)) {
      throw std::runtime_error("cannot save " + what + ": " + entry.path().string() +
                               " is not a regular file; a published folder holds plain files only");
    }
    if (name == kManifestFile) {
      throw std::runtime_error("cannot save " + what + ": the writer created " + entry.path().string() +
                               ", a name the folder reserves for its manifest");
    }
    Digest digest;
    const char* call = "";
    if (const int error_number = DigestFile(entry.path(), true, &digest, &call); error_number != 0) {
      ThrowIo(what, entry.path(), call, ErrorText(error_number));
    }
    digests[name] = digest;
  }
  if (ec) ThrowIo(what, folder, "listing", ec.message());
  nlohmann::json files = nlohmann::json::object();
  for (const auto& [name, digest] : digests)
    files[name] = {{"bytes", digest.bytes}, {"crc32c", digest.crc32c}};
  return files;
}

// Moves the complete folder to its destination, replacing one there without a moment in which neither the
// old nor the new one exists under some name.
void Rename(const FolderPaths& paths, const std::string& what) {
  std::error_code ec;
  const bool replacing = fs::exists(paths.destination, ec);
  if (replacing) {
    fs::remove_all(paths.aside, ec);
    fs::rename(paths.destination, paths.aside, ec);
    if (ec) ThrowIo(what, paths.destination, "rename aside", ec.message());
  }
  fs::rename(paths.temporary, paths.destination, ec);
  if (ec) {
    const std::string reason = ec.message();
    if (replacing) fs::rename(paths.aside, paths.destination, ec);  // put the old one back
    ThrowIo(what, paths.temporary, "rename to " + paths.destination.string(), reason);
  }
  SyncFolder(paths.destination.parent_path(), what);
  if (replacing) {
    fs::remove_all(paths.aside, ec);
    if (ec) ThrowIo(what, paths.aside, "removal of the replaced folder", ec.message());
  }
}

// The manifest's "files" as name → digest, or the reason they cannot be read.
std::optional<std::string> ExpectedFiles(const nlohmann::json& manifest,
                                         std::map<std::string, Digest>* files) {
  for (const auto& [name, info] : manifest.at("files").items()) {
    // Names come from a file on disk: refuse anything that would reach outside the folder.
    if (name.empty() || name == "." || name == ".." || name == kManifestFile ||
        name.find('/') != std::string::npos) {
      return std::string(kManifestFile) + " lists an invalid file name \"" + name + "\"";
    }
    const auto& bytes = info.at("bytes");
    const auto& crc = info.at("crc32c");
    if (!bytes.is_number_unsigned() || !crc.is_number_unsigned() || crc.get<uint64_t>() > UINT32_MAX) {
      return std::string(kManifestFile) + " entry for " + name + " needs unsigned \"bytes\" and \"crc32c\"";
    }
    (*files)[name] = Digest{bytes.get<uint64_t>(), static_cast<uint32_t>(crc.get<uint64_t>())};
  }
  return std::nullopt;
}

std::optional<std::string> FileProblem(const fs::path& file, const std::string& name, const Digest& want) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return name + " missing";
  Digest got;
  const char* call = "";
  if (const int error_number = DigestFile(file, false, &got, &call); error_number != 0) {
    return name + " unreadable (" + call + ": " + ErrorText(error_number) + ")";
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
  return std::nullopt;
}

}  // namespace

void SyncFolder(const fs::path& folder, const std::string& what) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_CLOEXEC | O_DIRECTORY);
  int error_number = fd < 0 ? errno : 0;
  if (fd >= 0) {
    if (::fsync(fd) != 0) error_number = errno;
    ::close(fd);
  }
  if (error_number != 0) ThrowIo(what, folder, "fsync of the folder", ErrorText(error_number));
}

void PublishFolder(const FolderPaths& paths, nlohmann::json header,
                   const std::function<void(const fs::path&)>& write, const std::string& what) {
  std::error_code ec;
  fs::create_directory(paths.temporary, ec);
  if (ec) ThrowIo(what, paths.temporary, "creating the folder", ec.message());
  try {
    write(paths.temporary);
    header["files"] = DescribeFiles(paths.temporary, what);
    // Last, so a folder with a manifest is a folder whose files are complete; this also fsyncs the folder.
    WriteFileAtomically(paths.temporary / kManifestFile, header.dump(2) + "\n");
    Rename(paths, what);
  } catch (...) {
    fs::remove_all(paths.temporary, ec);
    throw;
  }
}

std::optional<std::string> FolderProblem(const fs::path& folder, const std::string& format,
                                         nlohmann::json* manifest_out) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return std::string("folder missing");
  std::ifstream in(folder / kManifestFile, std::ios::binary);
  if (!in) return std::string(kManifestFile) + " missing";
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json manifest;
  std::map<std::string, Digest> expected;
  try {
    manifest = nlohmann::json::parse(text.str());
    const auto& found = manifest.at("format");
    if (!found.is_string() || found.get<std::string>() != format) {
      return std::string(kManifestFile) + " has format " + found.dump() + ", expected \"" + format + "\"";
    }
    if (auto problem = ExpectedFiles(manifest, &expected)) return problem;
  } catch (const nlohmann::json::exception& e) {
    return std::string(kManifestFile) + " unreadable (" + e.what() + ")";
  }
  for (const auto& [name, want] : expected) {
    if (auto problem = FileProblem(folder / name, name, want)) return problem;
  }
  if (manifest_out) *manifest_out = std::move(manifest);
  return std::nullopt;
}

}  // namespace aprl
