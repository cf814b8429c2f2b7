#include "aprl/app/trained_agent.h"

#include <iostream>
#include <string>

#include "aprl/agent/agent_state.h"
#include "aprl/core/error.h"
#include "aprl/task/observation.h"
#include "aprl/train/checkpoint_store.h"
#include "aprl/train/run_folder.h"

namespace aprl {
namespace {

std::unique_ptr<Agent> FreshAgent(const Config& config) {
  return MakeAgent(ObservationDim(config.task.hold_heading), kActionDim, config.agent,
                   static_cast<uint64_t>(config.run.seed));
}

}  // namespace

std::unique_ptr<Agent> LoadTrainedAgent(const std::filesystem::path& run, const Config& config) {
  std::unique_ptr<Agent> agent = FreshAgent(config);
  if (std::filesystem::exists(run / kFinalFolder / "actor.safetensors")) {
    LoadAgentNetworks(*agent, run / kFinalFolder);
    return agent;
  }
  const auto latest = CheckpointStore(run).LatestValid([](const std::string& w) { std::cerr << w << "\n"; });
  if (!latest)
    throw InputError(run.string() + " has neither final/ networks nor a valid checkpoint to evaluate");
  LoadAgent(*agent, *latest / "agent.safetensors");
  return agent;
}

std::unique_ptr<Agent> LoadCheckpointAgent(const std::filesystem::path& run, const Config& config,
                                           int64_t step) {
  std::string held;
  for (const std::filesystem::path& checkpoint : CheckpointStore(run).List()) {
    if (CheckpointStore::StepOf(checkpoint) == step) {
      CheckpointStore::Verify(checkpoint);
      std::unique_ptr<Agent> agent = FreshAgent(config);
      LoadAgent(*agent, checkpoint / "agent.safetensors");
      return agent;
    }
    held += (held.empty() ? "" : ", ") + std::to_string(CheckpointStore::StepOf(checkpoint));
  }
  throw InputError(run.string() + " has no checkpoint at step " + std::to_string(step) + "; it holds " +
                   (held.empty() ? std::string("none") : "steps " + held) +
                   " (train.keep_checkpoints sets how many are kept)");
}

}  // namespace aprl
