// How far a run has got, read only from its folder's files, so it works wherever the run ran (a local
// process, a Slurm node writing to a shared file system, or a copied folder).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace aprl {

struct RunProgress {
  enum class State { kPending, kStarted, kFinished, kUnreadable };
  State state = State::kPending;
  int64_t step = 0;                 // newest logged step (metrics.csv), or the newest checkpoint's
  int64_t total_steps = 0;          // train.steps of the run's config
  int64_t falls = 0;                // falls up to `step`
  double forward_velocity = 0;      // of the newest metrics row, m/s
  double wall_seconds = 0;          // training time up to `step`
  double seconds_since_update = 0;  // age of the newest file write (a stale "started" run is stopped)
  std::string problem;              // why the folder is unreadable
};

// The progress of the run in `dir`. Finished means its ending is complete (run_folder.h, IncompleteEnding):
// final/ checks out and summary.json reports train.steps steps and the evaluation.
RunProgress ReadRunProgress(const std::filesystem::path& dir);
// "pending", "started", "finished" or "unreadable".
std::string StateName(RunProgress::State state);

}  // namespace aprl
