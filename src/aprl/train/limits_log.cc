#include "aprl/train/limits_log.h"

#include <fstream>
#include <string>

namespace aprl {
namespace {

// The step of the last complete row of a CSV whose first column is the step; 0 for none.
int64_t LastStep(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  int64_t last = 0;
  bool header = true;
  while (std::getline(in, line)) {
    if (header || line.empty() || in.eof()) {  // the header, or a last line cut short (no newline)
      header = false;
      continue;
    }
    last = std::stoll(line.substr(0, line.find(',')));
  }
  return last;
}

}  // namespace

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
      last_shrink_step_(LastStep(run_dir / kShrinksFile)) {}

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
