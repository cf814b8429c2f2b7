// A folder of files that appears whole or not at all, and can be checked later: its files are written into
// a temporary sibling, listed with their sizes and CRC-32C in manifest.json (written last), and the folder
// is renamed into place. Checkpoints and a run's final/ networks are published this way.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace aprl {

inline constexpr char kManifestFile[] = "manifest.json";

// Where a published folder lives while it is written, and where the one it replaces waits meanwhile.
struct FolderPaths {
  std::filesystem::path destination;  // the published folder
  std::filesystem::path temporary;    // a fresh sibling, filled by the writer
  std::filesystem::path aside;        // the replaced folder, until the new one is in place
};

// Creates paths.temporary, fills it with write(temporary), records every regular file it holds (fsynced)
// in manifest.json as `header` plus "files", and renames it to paths.destination, replacing a folder there
// without a moment in which neither exists. On failure the temporary is removed and std::runtime_error
// names the file, the call and the reason ("cannot save <what>: ...").
void PublishFolder(const FolderPaths& paths, nlohmann::json header,
                   const std::function<void(const std::filesystem::path&)>& write, const std::string& what);
// Why `folder` does not check out against its manifest ("manifest.json missing", "<file> truncated (...)",
// "<file> checksum mismatch", a "format" other than `format`, ...), or nullopt; `manifest` (if not null)
// receives the parsed manifest.
std::optional<std::string> FolderProblem(const std::filesystem::path& folder, const std::string& format,
                                         nlohmann::json* manifest = nullptr);
// fsync of a folder's entries; std::runtime_error "cannot save <what>: ..." on failure.
void SyncFolder(const std::filesystem::path& folder, const std::string& what);

}  // namespace aprl
