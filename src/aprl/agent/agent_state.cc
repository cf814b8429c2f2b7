#include "aprl/agent/agent_state.h"

#include <string>

#include "aprl/core/error.h"
#include "aprl/nn/parameter_io.h"

namespace aprl {
namespace {

constexpr char kFormat[] = "aprl-agent-1";

ParameterList AllTensors(const AgentLayout& layout) {
  ParameterList all;
  for (const auto& network : layout.networks)
    all.insert(all.end(), network.tensors.begin(), network.tensors.end());
  return all;
}

std::map<std::string, std::string> Metadata(const AgentLayout& layout) {
  std::map<std::string, std::string> metadata = layout.shapes;
  metadata["format"] = kFormat;
  return metadata;
}

std::string Describe(const std::map<std::string, std::string>& shapes) {
  std::string text;
  for (const auto& [key, value] : shapes) {
    if (key == "algorithm") continue;
    text += (text.empty() ? "" : ", ") + key + " " + value;
  }
  return text;
}

// Refuses a file whose learner or layer sizes are not the agent's, naming both.
void CheckShapes(const AgentLayout& layout, const std::map<std::string, std::string>& metadata,
                 const std::string& origin) {
  std::map<std::string, std::string> found;
  bool same = true;
  for (const auto& [key, expected] : layout.shapes) {
    auto it = metadata.find(key);
    // Files from before the second learner hold a DroQ agent and say nothing of it.
    found[key] = it != metadata.end() ? it->second : key == "algorithm" ? "droq" : "(none)";
    same = same && found[key] == expected;
  }
  if (same) return;
  throw InputError(origin + ": the file holds a " + found["algorithm"] + " agent (" + Describe(found) +
                   ") but the config asks for a " + layout.shapes.at("algorithm") + " agent (" +
                   Describe(layout.shapes) +
                   "); load it with the learner and layer sizes it was trained with");
}

}  // namespace

void SaveAgentNetworks(Agent& agent, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const AgentLayout layout = agent.Layout();
  for (const auto& network : layout.networks) {
    TensorMap tensors;
    AddTensors(network.tensors, "", tensors);
    SaveSafetensors(dir / (network.file + ".safetensors"), tensors, Metadata(layout));
  }
}

void LoadAgentNetworks(Agent& agent, const std::filesystem::path& dir) {
  const AgentLayout layout = agent.Layout();
  for (const auto& network : layout.networks) {
    const std::filesystem::path path = dir / (network.file + ".safetensors");
    std::map<std::string, std::string> metadata;
    const TensorMap tensors = LoadSafetensors(path, &metadata);
    CheckShapes(layout, metadata, path.string());
    ReadTensors(tensors, "", network.tensors, path.string());
  }
}

void SaveAgentWeights(Agent& agent, const std::filesystem::path& path) {
  const AgentLayout layout = agent.Layout();
  TensorMap tensors;
  AddTensors(AllTensors(layout), "", tensors);
  SaveSafetensors(path, tensors, Metadata(layout));
}

void SaveAgentState(Agent& agent, const std::filesystem::path& path) {
  const AgentLayout layout = agent.Layout();
  TensorMap tensors;
  AddTensors(AllTensors(layout), "", tensors);
  std::map<std::string, std::string> metadata = Metadata(layout);
  for (Adam* adam : layout.optimizers) {
    const ParameterList& p = adam->parameters();
    AddTensors(p, adam->first_moments(), "adam_m/", tensors);
    AddTensors(p, adam->second_moments(), "adam_v/", tensors);
    metadata["adam_steps/" + p.front()->name] = std::to_string(adam->steps());
  }
  for (const auto& [name, rng] : layout.generators) metadata["rng/" + name] = RngStateText(rng->state());
  for (const auto& counter : layout.counters)
    metadata["count/" + counter.name] = std::to_string(counter.get());
  SaveSafetensors(path, tensors, metadata);
}

void LoadAgent(Agent& agent, const std::filesystem::path& path) {
  std::map<std::string, std::string> metadata;
  const TensorMap tensors = LoadSafetensors(path, &metadata);
  const std::string origin = path.string();
  const AgentLayout layout = agent.Layout();
  CheckShapes(layout, metadata, origin);
  ReadTensors(tensors, "", AllTensors(layout), origin);
  if (!metadata.contains("rng/init")) return;  // weights only
  for (Adam* adam : layout.optimizers) {
    const ParameterList& p = adam->parameters();
    ReadTensors(tensors, "adam_m/", p, adam->first_moments(), origin);
    ReadTensors(tensors, "adam_v/", p, adam->second_moments(), origin);
    adam->set_steps(std::stoll(metadata["adam_steps/" + p.front()->name]));
  }
  for (const auto& [name, rng] : layout.generators) {
    const auto it = metadata.find("rng/" + name);
    if (it == metadata.end()) throw InputError(origin + ": generator state rng/" + name + " is missing");
    rng->set_state(ParseRngState(it->second, origin));
  }
  for (const auto& counter : layout.counters) {
    const auto it = metadata.find("count/" + counter.name);
    if (it == metadata.end()) throw InputError(origin + ": counter count/" + counter.name + " is missing");
    counter.set(std::stoll(it->second));
  }
}

}  // namespace aprl
