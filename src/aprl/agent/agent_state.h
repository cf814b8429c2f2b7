// An agent as safetensors files: its network weights and normalisation statistics alone (for deployment and
// analysis in Python), or its whole training state (plus optimizer moments and counts, every generator and
// counter) for resume. Works on any learner through its AgentLayout.
#pragma once

#include <filesystem>

#include "aprl/agent/agent.h"

namespace aprl {

// Every network's tensors in one file; metadata names the learner and its layer sizes.
void SaveAgentWeights(Agent& agent, const std::filesystem::path& path);
// Everything SaveAgentWeights writes plus optimizer moments, step counts, generator states and counters.
void SaveAgentState(Agent& agent, const std::filesystem::path& path);
// One file per network in `dir` (created if needed), e.g. actor, critics, target_critics, dynamics and
// temperature .safetensors: the layout a user loads into PyTorch.
void SaveAgentNetworks(Agent& agent, const std::filesystem::path& dir);
// Reads what SaveAgentNetworks wrote; InputError naming a missing file or tensor, or a file of another
// learner or other layer sizes.
void LoadAgentNetworks(Agent& agent, const std::filesystem::path& dir);
// Reads a file of either kind (a weights-only file leaves optimizers and generators as they are);
// throws InputError naming the file for missing tensors, another learner or other layer sizes.
void LoadAgent(Agent& agent, const std::filesystem::path& path);

}  // namespace aprl
