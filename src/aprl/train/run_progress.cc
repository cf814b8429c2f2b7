#include "aprl/train/run_progress.h"

#include <algorithm>
#include <chrono>

#include "aprl/core/error.h"
#include "aprl/train/checkpoint_store.h"
#include "aprl/train/metrics_table.h"
#include "aprl/train/run_folder.h"

namespace aprl {
namespace {

double SecondsSinceWrite(const std::filesystem::path& path) {
  std::error_code error;
  const auto written = std::filesystem::last_write_time(path, error);
  if (error) return 0;
  const auto age = std::filesystem::file_time_type::clock::now() - written;
  return std::chrono::duration<double>(age).count();
}

void ReadMetrics(const std::filesystem::path& dir, RunProgress& progress) {
  const std::filesystem::path path = dir / kMetricsFile;
  if (!std::filesystem::exists(path)) return;
  const MetricsTable metrics = MetricsTable::Read(path);
  progress.step = std::max<int64_t>(progress.step, metrics.Last("step").value_or(0));
  progress.falls = static_cast<int64_t>(metrics.Last("falls").value_or(0));
  progress.forward_velocity = metrics.Last("forward_velocity").value_or(0);
  progress.wall_seconds = metrics.Last("wall_s").value_or(0);
  progress.seconds_since_update = SecondsSinceWrite(path);
}

}  // namespace

RunProgress ReadRunProgress(const std::filesystem::path& dir) {
  RunProgress progress;
  if (!std::filesystem::exists(dir / kRunConfigFile)) return progress;
  Config config;
  try {
    config = LoadRunConfig(dir);
    progress.total_steps = config.train.steps;
    progress.seconds_since_update = SecondsSinceWrite(dir / kRunConfigFile);
    const std::vector<std::filesystem::path> checkpoints = CheckpointStore(dir).List();
    if (!checkpoints.empty()) progress.step = CheckpointStore::StepOf(checkpoints.back());
    ReadMetrics(dir, progress);
  } catch (const InputError& e) {
    progress.state = RunProgress::State::kUnreadable;
    progress.problem = e.what();
    return progress;
  }
  progress.state = RunProgress::State::kStarted;
  if (!IncompleteEnding(dir, config)) {
    const auto summary = ReadJsonFile(dir / kSummaryFile);
    progress.state = RunProgress::State::kFinished;
    progress.step = summary->value("steps", progress.step);
    progress.falls = summary->value("falls", progress.falls);
    progress.wall_seconds = summary->value("wall_seconds", progress.wall_seconds);
  }
  return progress;
}

std::string StateName(RunProgress::State state) {
  switch (state) {
    case RunProgress::State::kPending:
      return "pending";
    case RunProgress::State::kStarted:
      return "started";
    case RunProgress::State::kFinished:
      return "finished";
    case RunProgress::State::kUnreadable:
      return "unreadable";
  }
  return "?";
}

}  // namespace aprl
