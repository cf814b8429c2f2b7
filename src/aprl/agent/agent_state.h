// The agent as safetensors files: its network weights alone (for deployment and analysis in Python), or
// its whole training state (weights, target critics, Adam moments and counts, every generator) for resume.
#pragma once

#include <filesystem>

#include "aprl/agent/droq_agent.h"

namespace aprl {

// Actor, critics, target critics, dynamics model and log α; metadata names the layer sizes.
void SaveAgentWeights(DroqAgent& agent, const std::filesystem::path& path);
// Everything SaveAgentWeights writes plus optimizer moments, step counts and generator states.
void SaveAgentState(DroqAgent& agent, const std::filesystem::path& path);
// One file per network in `dir` (created if needed): actor, critics, target_critics, dynamics and temperature
// .safetensors, the layout a user loads into PyTorch.
void SaveAgentNetworks(DroqAgent& agent, const std::filesystem::path& dir);
// Reads what SaveAgentNetworks wrote; InputError naming a missing file or tensor.
void LoadAgentNetworks(DroqAgent& agent, const std::filesystem::path& dir);
// Reads a file of either kind (a weights-only file leaves optimizers and generators as they are);
// throws InputError naming the file for missing tensors or other layer sizes.
void LoadAgent(DroqAgent& agent, const std::filesystem::path& path);

}  // namespace aprl
