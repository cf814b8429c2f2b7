#include "aprl/app/config_options.h"

#include "aprl/train/scenario.h"

namespace aprl {

void AddConfigOptions(CLI::App* command, ConfigOptions* options) {
  command->add_option("--config", options->path, "TOML config file (default: configs/aprl.toml)");
  command->add_option("--set", options->overrides, "override one key, e.g. --set agent.utd=10 (repeatable)")
      ->take_all();
  command->add_option("--scenario", options->scenario, "scenario: flat, ramp, mattress, grass, frozen_joint");
}

Config LoadConfig(const ConfigOptions& options) {
  std::vector<std::filesystem::path> files = {options.path.empty() ? DefaultConfigPath()
                                                                   : std::filesystem::path(options.path)};
  if (!options.scenario.empty()) files.push_back(ScenarioPath(options.scenario));
  return LoadConfigLayers(files, options.overrides);
}

}  // namespace aprl
