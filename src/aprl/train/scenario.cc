#include "aprl/train/scenario.h"

#include <algorithm>

#include "aprl/core/error.h"
#include "aprl/train/run_folder.h"

namespace aprl {
namespace {

std::filesystem::path ScenarioFolder() { return ResolveDataPath("configs/scenarios"); }

}  // namespace

std::vector<std::string> ScenarioNames() {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(ScenarioFolder(), error)) {
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::filesystem::path ScenarioPath(const std::string& name) {
  const std::vector<std::string> names = ScenarioNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError("unknown scenario '" + name + "': choose one of " + list + " (files in " +
                     ScenarioFolder().string() + ")");
  }
  return ScenarioFolder() / (name + ".toml");
}

Config RunConfigInScenario(const std::filesystem::path& run, const std::string& name,
                           const std::vector<std::string>& overrides) {
  LoadRunConfig(run);  // names the folder when it holds no run
  return LoadConfigLayers({run / kRunConfigFile, ScenarioPath(name)}, overrides);
}

}  // namespace aprl
