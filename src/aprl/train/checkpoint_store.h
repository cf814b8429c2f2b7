// The checkpoints of a run: folders runs/NAME/checkpoints/step_<k>/ holding the files a trainer writes
// plus a manifest with each file's size and CRC-32C. A checkpoint appears atomically (written into a
// temporary folder, fsynced, renamed) and only the newest `keep` are kept. A checkpoint that was refused is
// never deleted: it is moved to checkpoints/refused/ with a note of why, for inspection.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace aprl {

// A run folder holds checkpoints but none of them could be used; nothing was changed. Exits 1.
class CheckpointsRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CheckpointStore {
 public:
  // `run_dir` must exist; checkpoints go to run_dir / "checkpoints".
  CheckpointStore(const std::filesystem::path& run_dir, int keep = 2);

  // Calls write(folder) to fill a fresh temporary folder, records every regular file it holds in
  // manifest.json, then publishes it as step_<step> and removes all but the newest `keep` checkpoints.
  // Throws std::runtime_error naming the file on an I/O error; an existing checkpoint is never damaged.
  // Checkpoints with a larger step than `step` belong to the history a resumed run left behind (those it
  // refused): they are moved to refused/. Leftover temporary folders (.tmp_*) of an interrupted Save are
  // cleared first.
  std::filesystem::path Save(int64_t step, const std::function<void(const std::filesystem::path&)>& write);
  // The newest checkpoint whose manifest and files check out; each one refused on the way (missing manifest,
  // missing or truncated file, checksum mismatch) is reported through `warn` with its path and reason.
  std::optional<std::filesystem::path> LatestValid(const std::function<void(const std::string&)>& warn) const;
  // Resumes from the newest checkpoint that checks out and that load(checkpoint) accepts (an InputError from
  // it refuses that checkpoint: a state of another format, step or size), trying older ones in turn and
  // reporting each refusal through `warn`. Once one has loaded, the refused ones are moved to refused/.
  // Returns nullopt when there is no checkpoint at all. Throws CheckpointsRefused, naming each checkpoint
  // and why, and changes nothing, when there are checkpoints and none loads.
  std::optional<std::filesystem::path> LoadNewest(
      const std::function<void(const std::filesystem::path&)>& load,
      const std::function<void(const std::string&)>& warn);
  // Throws InputError naming the file and reason when `checkpoint` does not check out.
  static void Verify(const std::filesystem::path& checkpoint);
  // The step of a checkpoint folder name step_<k>.
  static int64_t StepOf(const std::filesystem::path& checkpoint);
  // Existing checkpoint folders, oldest first.
  std::vector<std::filesystem::path> List() const;
  // Where refused checkpoints go: checkpoints/refused/, each beside a <name>.txt that says why.
  std::filesystem::path refused_dir() const { return dir_ / "refused"; }

 private:
  // Moves `checkpoint` to refused/ and writes `reason` beside it.
  void SetAside(const std::filesystem::path& checkpoint, const std::string& reason);

  std::filesystem::path dir_;
  int keep_;
};

}  // namespace aprl
