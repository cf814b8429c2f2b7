// `aprl show-config`: prints the resolved configuration (defaults, file, overrides) as TOML.
#include <iostream>
#include <memory>

#include "aprl/app/commands.h"
#include "aprl/app/config_options.h"

namespace aprl {

void AddShowConfigCommand(CLI::App& app) {
  auto options = std::make_shared<ConfigOptions>();
  CLI::App* command = app.add_subcommand("show-config", "Print the resolved config as TOML");
  AddConfigOptions(command, options.get());
  command->callback([options] { std::cout << ConfigToToml(LoadConfig(*options)); });
}

}  // namespace aprl
