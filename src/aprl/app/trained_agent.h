// The trained agent of a run folder, for the commands that use a policy (eval, finetune, render).
#pragma once

#include <filesystem>
#include <memory>

#include "aprl/agent/agent.h"
#include "aprl/train/config.h"

namespace aprl {

// The run's agent: final/ networks when the run is complete, else its newest valid checkpoint's.
// InputError when the folder has neither.
std::unique_ptr<Agent> LoadTrainedAgent(const std::filesystem::path& run, const Config& config);

}  // namespace aprl
