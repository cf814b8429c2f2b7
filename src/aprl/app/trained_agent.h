// The trained agent of a run folder, for the commands that use a policy (eval, finetune, render).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>

#include "aprl/agent/agent.h"
#include "aprl/train/config.h"

namespace aprl {

// The run's agent: final/ networks when the run is complete, else its newest valid checkpoint's.
// InputError when the folder has neither.
std::unique_ptr<Agent> LoadTrainedAgent(const std::filesystem::path& run, const Config& config);
// The agent of the run's checkpoint at `step` (checkpoints/step_<step>, verified first). InputError naming
// the steps it holds when there is none at `step`, or naming the file and reason when it does not check out.
std::unique_ptr<Agent> LoadCheckpointAgent(const std::filesystem::path& run, const Config& config,
                                           int64_t step);

}  // namespace aprl
