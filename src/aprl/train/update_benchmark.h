// The learners' throughput benchmark behind `aprl bench`: one critic update and one environment step of
// updates (utd critic + actor + temperature + dynamics) of each learner, timed against its plain PyTorch twin.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "aprl/agent/agent_settings.h"

namespace aprl {

struct UpdateBenchmarkSettings {
  int obs_dim = 59;
  int action_dim = 12;
  std::vector<std::string> algorithms = kAlgorithms;  // the learners to time
  int repetitions = 40;           // timed repetitions of each measurement, per configuration
  int warmup = 3;                 // untimed environment steps first
  int rounds = 4;                 // repetitions are split into rounds that alternate with the twin
  std::vector<int> threads = {1, 2};
  bool torch = true;              // also time bench/compare/<algorithm>_torch.py
  std::string python = "/usr/bin/python3";  // Debian's python with python3-torch
  std::filesystem::path torch_folder;       // default: bench/compare of the source tree
};

struct TimingSummary {
  double median_ms = 0, p10_ms = 0, p90_ms = 0, min_ms = 0, max_ms = 0;
  int samples = 0;
};

struct ThreadTiming {
  int threads = 0;
  TimingSummary env_step, critic_update;
};

// One learner's timings.
struct LearnerBenchmark {
  std::string algorithm;
  std::vector<ThreadTiming> ours;
  int best_threads = 0;                      // the thread count with the lowest env-step median
  std::optional<TimingSummary> torch_env_step, torch_critic_update;
  int torch_threads = 0;
  std::string torch_version;
  std::string torch_error;                   // why the twin did not run, if it did not
  double env_step_gflop = 0;                 // matrix-product FLOPs of one environment step of updates
  double critic_update_gflop = 0;
};

struct UpdateBenchmarkResult {
  std::vector<LearnerBenchmark> learners;  // in the order of settings.algorithms
};

// Summary statistics of timings in milliseconds.
TimingSummary Summarize(std::vector<double> samples_ms);
// Runs the benchmark with `agent`'s settings for each learner; `progress` gets one line per finished round.
UpdateBenchmarkResult RunUpdateBenchmark(const AgentSettings& agent, const UpdateBenchmarkSettings& settings,
                                         const std::function<void(const std::string&)>& progress);

}  // namespace aprl
