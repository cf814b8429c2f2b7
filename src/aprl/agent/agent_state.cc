#include "aprl/agent/agent_state.h"

#include <string>

#include "aprl/core/error.h"
#include "aprl/nn/parameter_io.h"

namespace aprl {
namespace {

// The agent's optimizers, in a fixed order.
std::vector<Adam*> Optimizers(DroqAgent& agent) {
  std::vector<Adam*> optimizers = {&agent.actor().optimizer()};
  for (int k = 0; k < agent.critics().size(); ++k) optimizers.push_back(&agent.critics().optimizer(k));
  optimizers.push_back(&agent.dynamics().optimizer());
  optimizers.push_back(&agent.temperature().optimizer());
  return optimizers;
}

ParameterList Weights(DroqAgent& agent) {
  ParameterList all;
  auto add = [&all](const ParameterList& p) { all.insert(all.end(), p.begin(), p.end()); };
  add(agent.actor().network().parameters());
  for (int k = 0; k < agent.critics().size(); ++k) {
    add(agent.critics().critic(k).parameters());
    add(agent.critics().target(k).parameters());
  }
  add(agent.dynamics().network().parameters());
  all.push_back(&agent.temperature().log_alpha());
  return all;
}

std::map<std::string, std::string> Shapes(DroqAgent& agent) {
  auto widths = [](const std::vector<int>& w) {
    std::string s;
    for (int x : w) s += (s.empty() ? "" : ",") + std::to_string(x);
    return s;
  };
  const AgentSettings& s = agent.settings();
  return {{"format", "aprl-agent-1"},
          {"actor_hidden", widths(s.actor_hidden)},
          {"critic_hidden", widths(s.critic_hidden)},
          {"dynamics_hidden", widths(s.dynamics_hidden)},
          {"num_critics", std::to_string(s.num_critics)}};
}

// The networks as SaveAgentNetworks writes them: file stem and parameters.
std::vector<std::pair<std::string, ParameterList>> Networks(DroqAgent& agent) {
  ParameterList critics, targets;
  for (int k = 0; k < agent.critics().size(); ++k) {
    const ParameterList& c = agent.critics().critic(k).parameters();
    const ParameterList& t = agent.critics().target(k).parameters();
    critics.insert(critics.end(), c.begin(), c.end());
    targets.insert(targets.end(), t.begin(), t.end());
  }
  return {{"actor", agent.actor().network().parameters()},
          {"critics", critics},
          {"target_critics", targets},
          {"dynamics", agent.dynamics().network().parameters()},
          {"temperature", {&agent.temperature().log_alpha()}}};
}

}  // namespace

void SaveAgentNetworks(DroqAgent& agent, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  for (const auto& [stem, params] : Networks(agent)) {
    TensorMap tensors;
    AddTensors(params, "", tensors);
    SaveSafetensors(dir / (stem + ".safetensors"), tensors, Shapes(agent));
  }
}

void LoadAgentNetworks(DroqAgent& agent, const std::filesystem::path& dir) {
  for (const auto& [stem, params] : Networks(agent)) {
    const std::filesystem::path path = dir / (stem + ".safetensors");
    ReadTensors(LoadSafetensors(path), "", params, path.string());
  }
}

void SaveAgentWeights(DroqAgent& agent, const std::filesystem::path& path) {
  TensorMap tensors;
  AddTensors(Weights(agent), "", tensors);
  SaveSafetensors(path, tensors, Shapes(agent));
}

void SaveAgentState(DroqAgent& agent, const std::filesystem::path& path) {
  TensorMap tensors;
  AddTensors(Weights(agent), "", tensors);
  std::map<std::string, std::string> metadata = Shapes(agent);
  for (Adam* adam : Optimizers(agent)) {
    const ParameterList& p = adam->parameters();
    AddTensors(p, adam->first_moments(), "adam_m/", tensors);
    AddTensors(p, adam->second_moments(), "adam_v/", tensors);
    metadata["adam_steps/" + p.front()->name] = std::to_string(adam->steps());
  }
  for (auto& [name, rng] : agent.generators()) metadata["rng/" + name] = RngStateText(rng->state());
  SaveSafetensors(path, tensors, metadata);
}

void LoadAgent(DroqAgent& agent, const std::filesystem::path& path) {
  std::map<std::string, std::string> metadata;
  const TensorMap tensors = LoadSafetensors(path, &metadata);
  const std::string origin = path.string();
  for (const auto& [key, value] : Shapes(agent)) {
    if (metadata[key] != value) {
      throw InputError(origin + ": " + key + " is '" + metadata[key] + "' in the file but '" + value +
                       "' in the config; load it with the layer sizes it was trained with");
    }
  }
  ReadTensors(tensors, "", Weights(agent), origin);
  if (!metadata.contains("rng/init")) return;  // weights only
  for (Adam* adam : Optimizers(agent)) {
    const ParameterList& p = adam->parameters();
    ReadTensors(tensors, "adam_m/", p, adam->first_moments(), origin);
    ReadTensors(tensors, "adam_v/", p, adam->second_moments(), origin);
    adam->set_steps(std::stoll(metadata["adam_steps/" + p.front()->name]));
  }
  for (auto& [name, rng] : agent.generators()) {
    const auto it = metadata.find("rng/" + name);
    if (it == metadata.end()) throw InputError(origin + ": generator state rng/" + name + " is missing");
    rng->set_state(ParseRngState(it->second, origin));
  }
}

}  // namespace aprl
