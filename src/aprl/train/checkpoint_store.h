// The checkpoints of a run: folders runs/NAME/checkpoints/step_<k>/ holding the files a trainer writes
// plus a manifest with each file's size and CRC-32C. A checkpoint appears atomically (written into a
// temporary folder, fsynced, renamed) and only the newest `keep` are kept.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace aprl {

class CheckpointStore {
 public:
  // `run_dir` must exist; checkpoints go to run_dir / "checkpoints".
  CheckpointStore(const std::filesystem::path& run_dir, int keep = 2);

  // Calls write(folder) to fill a fresh temporary folder, records every regular file it holds in
  // manifest.json, then publishes it as step_<step> and removes all but the newest `keep` checkpoints.
  // Throws std::runtime_error naming the file on an I/O error; an existing checkpoint is never damaged.
  // Checkpoints with a larger step than `step` are removed too: they belong to the history a resumed run
  // left behind. Leftover temporary folders (.tmp_*) of an interrupted Save are cleared first.
  std::filesystem::path Save(int64_t step, const std::function<void(const std::filesystem::path&)>& write);
  // The newest checkpoint whose manifest and files check out; each one refused on the way (missing manifest,
  // missing or truncated file, checksum mismatch) is reported through `warn` with its path and reason.
  std::optional<std::filesystem::path> LatestValid(const std::function<void(const std::string&)>& warn) const;
  // Throws InputError naming the file and reason when `checkpoint` does not check out.
  static void Verify(const std::filesystem::path& checkpoint);
  // The step of a checkpoint folder name step_<k>.
  static int64_t StepOf(const std::filesystem::path& checkpoint);
  // Existing checkpoint folders, oldest first.
  std::vector<std::filesystem::path> List() const;

 private:
  std::filesystem::path dir_;
  int keep_;
};

}  // namespace aprl
