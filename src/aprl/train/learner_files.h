// What the simulated and the real-time trainer share about the learner's state: the files of a checkpoint
// (agent, replay buffer, fall critic, state document), the run counters in JSON, and the checks that stop
// a run whose numbers are no longer finite.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "aprl/agent/agent.h"
#include "aprl/agent/replay_buffer.h"
#include "aprl/agent/safety_critic.h"
#include "aprl/core/error.h"
#include "aprl/limits/dynamics_surprise.h"
#include "aprl/limits/soft_limit.h"
#include "aprl/train/interval_metrics.h"

namespace aprl {

// Training stopped because a loss or a weight is not finite; the last good checkpoint is kept.
class TrainingDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The fall critic's file, in a checkpoint and in final/.
inline constexpr char kSafetyCriticFile[] = "safety_critic.safetensors";

// Writes the agent, the replay buffer, the fall critic (when not null) and `state` into checkpoint `dir`.
void SaveLearnerFiles(const std::filesystem::path& dir, Agent& agent, const ReplayBuffer& buffer,
                      SafetyCritic* safety, const nlohmann::json& state);
// Reads them back from a checked checkpoint; returns the state document (InputError naming a bad file).
// check_state(state) runs first, before anything is loaded: it throws InputError (nlohmann::json::exception
// for a missing key) when the document is not this trainer's; the state's step must be the folder's.
nlohmann::json LoadLearnerFiles(const std::filesystem::path& checkpoint, Agent& agent,
                                ReplayBuffer& buffer, SafetyCritic* safety,
                                const std::function<void(const nlohmann::json&)>& check_state);
// The state document's path in `checkpoint`, for error messages.
std::filesystem::path StateFilePath(const std::filesystem::path& checkpoint);

// The counters that both a checkpoint's state and summary.json carry, under the same names.
void AddCounters(const RunCounters& counters, nlohmann::json& j);
// Reads what AddCounters wrote (and "step"); nlohmann::json::exception when a key is missing.
void ReadCounters(const nlohmann::json& j, RunCounters& counters);

// The learning state a checkpoint's document holds besides the counters: the soft limit, the surprise
// statistics and the metrics of the interval in progress.
void AddLearningState(const SoftLimit& soft_limit, const DynamicsSurprise& surprise,
                      const IntervalMetrics& interval, nlohmann::json& j);
void RestoreLearningState(const nlohmann::json& j, SoftLimit& soft_limit, DynamicsSurprise& surprise,
                          IntervalMetrics& interval);
// summary.json of a finished run: the counters, the shrinks and resets, the final A and the step rate.
nlohmann::json RunSummary(const RunCounters& counters, const SoftLimit& soft_limit,
                          const LimitsSettings& limits);

// Runs `read` on a state document; a missing key or bad value becomes an InputError naming `origin`.
template <typename Read>
void ReadState(const std::string& origin, Read read) {
  try {
    read();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin + ": " + e.what());
  } catch (const InputError& e) {
    throw InputError(origin + ": " + e.what());
  }
}

// TrainingDiverged when a loss of `info` is not finite at `step`.
void CheckFinite(const UpdateInfo& info, int64_t step);
// TrainingDiverged when a weight or normalisation statistic of any of the agent's networks is not finite.
void CheckFiniteWeights(Agent& agent, int64_t step);

}  // namespace aprl
