#include "aprl/app/trained_agent.h"

#include <iostream>

#include "aprl/agent/agent_state.h"
#include "aprl/core/error.h"
#include "aprl/task/observation.h"
#include "aprl/train/checkpoint_store.h"
#include "aprl/train/run_folder.h"

namespace aprl {

std::unique_ptr<Agent> LoadTrainedAgent(const std::filesystem::path& run, const Config& config) {
  std::unique_ptr<Agent> agent = MakeAgent(ObservationDim(config.task.hold_heading), kActionDim, config.agent,
                                           static_cast<uint64_t>(config.run.seed));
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

}  // namespace aprl
