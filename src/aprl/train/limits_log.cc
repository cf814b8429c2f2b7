#include "aprl/train/limits_log.h"

#include <string>

#include "aprl/train/metrics_table.h"

namespace aprl {

const std::vector<std::string>& LimitsLog::StepColumns() {
  static const std::vector<std::string> columns = {"step", "surprise",   "signal", "threshold",
                                                    "fell", "soft_limit", "shrunk"};
  return columns;
}

const std::vector<std::string>& LimitsLog::ShrinkColumns() {
  static const std::vector<std::string> columns = {"step",         "surprise",    "signal",          "fell",
                                                   "limit_before", "limit_after", "steps_since_last"};
  return columns;
}

LimitsLog::LimitsLog(const std::filesystem::path& run_dir)
    : steps_(run_dir / kLimitsFile, StepColumns()),
      shrinks_(run_dir / kShrinksFile, ShrinkColumns()),
      last_shrink_step_(static_cast<int64_t>(
          MetricsTable::Read(run_dir / kShrinksFile).Last("step").value_or(0))) {}

void LimitsLog::TruncateAfter(const std::filesystem::path& run_dir, int64_t step) {
  MetricsWriter::TruncateAfter(run_dir / kLimitsFile, step);
  MetricsWriter::TruncateAfter(run_dir / kShrinksFile, step);
}

void LimitsLog::Record(const LimitStep& s, const SoftLimitEvent& event) {
  steps_.Write({static_cast<double>(s.step), s.surprise, s.signal, s.threshold, s.fell ? 1.0 : 0.0,
                s.soft_limit, event.shrunk ? 1.0 : 0.0});
  if (!event.shrunk) return;
  shrinks_.Write({static_cast<double>(s.step), s.surprise, s.signal, s.fell ? 1.0 : 0.0, s.soft_limit,
                  s.limit_after, static_cast<double>(s.step - last_shrink_step_)});
  last_shrink_step_ = s.step;
}

}  // namespace aprl
