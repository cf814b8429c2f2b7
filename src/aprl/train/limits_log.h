// The soft limit's trace, for studying when and why it shrinks: limits.csv has one row per environment step
// (the newest transition's surprise, the signal the rule saw and its threshold, whether the step was a fall,
// A of the step's updates, whether it shrank), shrinks.csv one row per shrink (A before and after, steps since the previous
// one). Both are appended and flushed row by row like metrics.csv and cut back to a checkpoint on resume.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "aprl/limits/soft_limit.h"
#include "aprl/train/metrics_writer.h"
#include "aprl/train/run_folder.h"

namespace aprl {

// One environment step as the soft limit saw it.
struct LimitStep {
  int64_t step = 0;       // environment steps done, this one included (metrics.csv's step)
  double surprise = 0;    // the dynamics model's (normalised) error on this step's transition
  double signal = 0;      // what the rule compared with Δ_M: the surprise, 0 before it counts, or the EMA input
  bool fell = false;      // the transition ended in a fall
  double soft_limit = 0;  // A_curr of the step's updates; NaN for methods without A
  double limit_after = 0;  // A after the step's rule (where growth restarts after a shrink)
  double threshold = 0;    // the Δ the surprise was compared with
};

class LimitsLog {
 public:
  // Opens (appends to) both files of `run_dir`; the steps since the last shrink continue from shrinks.csv.
  explicit LimitsLog(const std::filesystem::path& run_dir);

  // Cuts both files back to the rows of steps <= step (call before constructing a log on a resumed run).
  static void TruncateAfter(const std::filesystem::path& run_dir, int64_t step);

  // Appends the step's row, and a shrinks.csv row when event.shrunk.
  void Record(const LimitStep& step, const SoftLimitEvent& event);

  // The two files' headers.
  static const std::vector<std::string>& StepColumns();
  static const std::vector<std::string>& ShrinkColumns();

 private:
  MetricsWriter steps_, shrinks_;
  int64_t last_shrink_step_ = 0;  // 0: none yet (counted from the run's start)
};

}  // namespace aprl
