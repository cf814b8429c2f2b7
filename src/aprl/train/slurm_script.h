// A sweep on a Slurm cluster: sweep.sbatch, a job array with one task per run, each task running its run
// through `aprl sweep --task`, which trains or resumes it, so a requeued task continues from its checkpoint.
#pragma once

#include <filesystem>
#include <string>

#include "aprl/train/sweep.h"

namespace aprl {

inline constexpr char kSlurmScriptFile[] = "sweep.sbatch";

struct SlurmSettings {
  std::string time = "04:00:00";  // --time of each task (a 40 000-step run takes about 35 min on 2 cores)
  std::string memory = "4G";      // --mem of each task
  std::string partition;          // --partition; empty: the cluster's default
  std::string binary;             // the `aprl` executable, as the nodes see it
};

// The text of sweep.sbatch for `sweep` (its folder as the nodes see it, the working directory of the task).
std::string SlurmScript(const Sweep& sweep, const SlurmSettings& settings);
// Writes sweep.sbatch into the sweep folder and returns its path; InputError for a malformed --time/--mem.
std::filesystem::path WriteSlurmScript(const Sweep& sweep, const SlurmSettings& settings);
// Submits `script` with `sbatch --parsable` and returns the job id; InputError with sbatch's message when
// it refuses (no sbatch, no controller, a bad option).
std::string SubmitSlurmScript(const std::filesystem::path& script);

}  // namespace aprl
