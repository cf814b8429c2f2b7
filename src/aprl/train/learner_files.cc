#include "aprl/train/learner_files.h"

#include <cmath>
#include <fstream>
#include <string>

#include "aprl/agent/agent_state.h"
#include "aprl/core/atomic_file.h"
#include "aprl/train/checkpoint_store.h"
#include "aprl/train/run_action_limits.h"

namespace aprl {
namespace {

constexpr char kAgentFile[] = "agent.safetensors";
constexpr char kReplayFile[] = "replay.bin";
constexpr char kStateFile[] = "state.json";

}  // namespace

std::filesystem::path StateFilePath(const std::filesystem::path& checkpoint) {
  return checkpoint / kStateFile;
}

void SaveLearnerFiles(const std::filesystem::path& dir, Agent& agent, const ReplayBuffer& buffer,
                      SafetyCritic* safety, const nlohmann::json& state) {
  SaveAgentState(agent, dir / kAgentFile);
  buffer.Save(dir / kReplayFile);
  if (safety) SaveSafetyCriticState(*safety, dir / kSafetyCriticFile);
  WriteFileAtomically(dir / kStateFile, state.dump());
}

nlohmann::json LoadLearnerFiles(const std::filesystem::path& checkpoint, Agent& agent,
                                ReplayBuffer& buffer, SafetyCritic* safety,
                                const std::function<void(const nlohmann::json&)>& check_state) {
  const std::filesystem::path state_path = StateFilePath(checkpoint);
  std::ifstream in(state_path);
  nlohmann::json state;
  ReadState(state_path.string(), [&] {
    state = nlohmann::json::parse(in);
    check_state(state);
    const int64_t step = state.at("step").get<int64_t>();
    // A state copied into another checkpoint's folder would resume with the wrong history.
    if (step != CheckpointStore::StepOf(checkpoint)) {
      throw InputError("says step " + std::to_string(step) + " but its checkpoint is " +
                       checkpoint.filename().string());
    }
  });
  LoadAgent(agent, checkpoint / kAgentFile);
  buffer = ReplayBuffer::Load(checkpoint / kReplayFile);
  if (safety) LoadSafetyCritic(*safety, checkpoint / kSafetyCriticFile);
  return state;
}

void AddCounters(const RunCounters& c, nlohmann::json& j) {
  j["episodes"] = c.episodes;
  j["falls"] = c.falls;
  j["updates"] = c.updates;
  j["sim_warnings"] = c.sim_warnings;
  j["wall_seconds"] = c.wall_seconds;
}

void ReadCounters(const nlohmann::json& j, RunCounters& c) {
  c.step = j.at("step").get<int64_t>();
  c.episodes = j.at("episodes").get<int64_t>();
  c.falls = j.at("falls").get<int64_t>();
  c.updates = j.at("updates").get<int64_t>();
  c.sim_warnings = j.value("sim_warnings", int64_t{0});  // absent in checkpoints before it existed
  c.wall_seconds = j.at("wall_seconds").get<double>();
}

void AddLearningState(const SoftLimit& soft_limit, const DynamicsSurprise& surprise,
                      const IntervalMetrics& interval, nlohmann::json& j) {
  j["soft_limit"] = soft_limit.SaveState();
  j["surprise"] = surprise.SaveState();
  j["interval"] = interval.SaveState();
}

void RestoreLearningState(const nlohmann::json& j, SoftLimit& soft_limit, DynamicsSurprise& surprise,
                          IntervalMetrics& interval) {
  soft_limit.RestoreState(j.at("soft_limit").get<std::vector<double>>());
  surprise.RestoreState(j.at("surprise").get<std::vector<double>>());
  interval.RestoreState(j.at("interval").get<std::vector<double>>());
}

nlohmann::json RunSummary(const RunCounters& counters, const SoftLimit& soft_limit,
                          const LimitsSettings& limits) {
  nlohmann::json summary;
  summary["steps"] = counters.step;
  AddCounters(counters, summary);
  summary["shrinks"] = counters.shrinks;
  summary["resets"] = counters.resets;
  if (UsesSoftLimit(limits)) summary["final_soft_limit"] = soft_limit.value();
  summary["env_steps_per_s"] = counters.wall_seconds > 0 ? counters.step / counters.wall_seconds : 0;
  return summary;
}

void CheckFinite(const UpdateInfo& info, int64_t step) {
  const std::pair<const char*, float> values[] = {{"critic loss", info.critic_loss},
                                                  {"actor loss", info.actor_loss},
                                                  {"temperature", info.temperature},
                                                  {"dynamics loss", info.dynamics_loss}};
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value)) {
      throw TrainingDiverged("the " + std::string(name) + " is " + std::to_string(value) + " at step " +
                             std::to_string(step) + "; training stopped, the last good checkpoint is kept");
    }
  }
}

void CheckFiniteWeights(Agent& agent, int64_t step) {
  for (const AgentLayout::Network& network : agent.Layout().networks) {
    for (const Parameter* p : network.tensors) {
      if (!p->value.allFinite()) {
        throw TrainingDiverged("weight " + p->name + " is not finite at step " + std::to_string(step) +
                               "; training stopped, the last good checkpoint is kept");
      }
    }
  }
}

}  // namespace aprl
