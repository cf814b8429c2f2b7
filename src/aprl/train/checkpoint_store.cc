#include "aprl/train/checkpoint_store.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

#include "aprl/core/atomic_file.h"
#include "aprl/core/error.h"
#include "aprl/core/folder_manifest.h"

namespace aprl {
namespace {

namespace fs = std::filesystem;

constexpr char kFormat[] = "aprl-checkpoint-1";
constexpr char kStepPrefix[] = "step_";
// Everything Save leaves behind when interrupted starts with this, so List never mistakes it for a
// checkpoint.
constexpr char kTemporaryPrefix[] = ".tmp_";
constexpr char kAsidePrefix[] = ".tmp_old_";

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

// Why `checkpoint` does not check out ("<file> <reason>"), or nullopt when it does.
std::optional<std::string> Problem(const fs::path& checkpoint) {
  nlohmann::json manifest;
  if (auto problem = FolderProblem(checkpoint, kFormat, &manifest)) return problem;
  const auto& step = manifest.value("step", nlohmann::json());
  if (!step.is_number_integer()) return std::string(kManifestFile) + " step is not an integer";
  // A folder renamed by hand would otherwise resume with the wrong step count.
  const std::optional<int64_t> named = ParseStepName(FolderName(checkpoint));
  if (named && step.get<int64_t>() != *named) {
    return std::string(kManifestFile) + " says step " + step.dump() + " but the folder is " +
           FolderName(checkpoint);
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
    SyncFolder(dir_.parent_path(), "checkpoint");
  }
  RemoveLeftovers(dir_);

  const std::string pid = std::to_string(::getpid());
  const fs::path final_path = dir_ / StepName(step);
  PublishFolder(
      {.destination = final_path,
       .temporary = dir_ / (std::string(kTemporaryPrefix) + "step_" + std::to_string(step) + "_" + pid),
       .aside = dir_ / (std::string(kAsidePrefix) + final_path.filename().string() + "_" + pid)},
      {{"format", kFormat}, {"step", step}}, write, "checkpoint");

  // Checkpoints beyond the one just saved come from a future this run abandoned when it resumed from an
  // earlier step (they were refused); left in place, the next resume would jump back into that history.
  std::vector<fs::path> checkpoints = List();
  bool removed = false;
  for (const fs::path& checkpoint : checkpoints) {
    if (StepOf(checkpoint) > step) {
      SetAside(checkpoint,
               "a later step than step " + std::to_string(step) + ", which the run continued from instead");
    }
  }
  std::erase_if(checkpoints, [step](const fs::path& p) { return StepOf(p) > step; });
  for (size_t i = 0; i + static_cast<size_t>(keep_) < checkpoints.size(); ++i) {
    RemoveCheckpointFolder(dir_, checkpoints[i]);
    removed = true;
  }
  if (removed) SyncFolder(dir_, "checkpoint");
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

std::optional<fs::path> CheckpointStore::LoadNewest(const std::function<void(const fs::path&)>& load,
                                                    const std::function<void(const std::string&)>& warn) {
  const std::vector<fs::path> checkpoints = List();
  std::vector<std::pair<fs::path, std::string>> refused;
  for (auto it = checkpoints.rbegin(); it != checkpoints.rend(); ++it) {
    std::optional<std::string> problem = Problem(*it);
    if (!problem) {
      try {
        load(*it);
      } catch (const InputError& e) {
        problem = e.what();
      }
    }
    if (!problem) {
      for (const auto& [checkpoint, reason] : refused) SetAside(checkpoint, reason);
      return *it;
    }
    if (warn) warn("refusing checkpoint " + it->string() + ": " + *problem + "; trying the previous one");
    refused.emplace_back(*it, *problem);
  }
  if (refused.empty()) return std::nullopt;
  std::string message = "no usable checkpoint in " + dir_.string() + ":";
  for (const auto& [checkpoint, reason] : refused) message += "\n  " + checkpoint.string() + ": " + reason;
  throw CheckpointsRefused(message +
                           "\nnothing in the run folder was changed; to start the run over on purpose, train "
                           "it again with --force, or into a new --out");
}

void CheckpointStore::SetAside(const fs::path& checkpoint, const std::string& reason) {
  const fs::path refused = refused_dir();
  std::error_code ec;
  fs::create_directories(refused, ec);
  if (ec) ThrowIo(refused, "creating the folder", ec.message());
  // A step refused twice (in two resumes) keeps both copies.
  fs::path target = refused / checkpoint.filename();
  for (int k = 2; fs::exists(target, ec); ++k)
    target = refused / (checkpoint.filename().string() + "." + std::to_string(k));
  fs::rename(checkpoint, target, ec);
  if (ec) ThrowIo(checkpoint, "moving it to " + refused.string(), ec.message());
  WriteFileAtomically(target.string() + ".txt", "refused: " + reason + "\n");
  SyncFolder(dir_, "checkpoint");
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
