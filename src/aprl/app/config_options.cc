#include "aprl/app/config_options.h"

namespace aprl {

void AddConfigOptions(CLI::App* command, ConfigOptions* options) {
  command->add_option("--config", options->path, "TOML config file (default: configs/aprl.toml)");
  command->add_option("--set", options->overrides, "override one key, e.g. --set agent.utd=10 (repeatable)")
      ->take_all();
}

Config LoadConfig(const ConfigOptions& options) {
  return LoadConfig(options.path.empty() ? DefaultConfigPath() : std::filesystem::path(options.path),
                    options.overrides);
}

}  // namespace aprl
