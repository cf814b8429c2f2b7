// The local pool of a sweep: up to `jobs` runs at a time, each an `aprl` child process with its output in
// the sweep's logs/ folder. Finished runs are skipped, started ones resumed.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "aprl/train/sweep.h"

namespace aprl {

struct PoolSettings {
  int jobs = 1;        // runs at the same time
  std::string binary;  // the `aprl` executable the runs use
  double poll_seconds = 0.5;
};

struct PoolResult {
  int finished = 0;      // runs complete (including those already complete before)
  int failed = 0;        // runs whose process exited with an error
  bool stopped = false;  // `stop` was set: running children were asked to checkpoint and stop
};

// Runs every unfinished run of `sweep`; `log` gets one line per start and end. When `stop` becomes true,
// the children get SIGTERM (they checkpoint), the pool waits for them and returns.
PoolResult RunSweepLocally(Sweep& sweep, const PoolSettings& settings, const std::atomic<bool>& stop,
                           const std::function<void(const std::string&)>& log);

}  // namespace aprl
