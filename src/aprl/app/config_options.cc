#include "aprl/app/config_options.h"

#include <limits>

#include "aprl/train/scenario.h"

namespace aprl {
namespace {

CLI::Validator RealAbove(double bound, bool inclusive, const std::string& name) {
  return CLI::Validator(
      [=](std::string& input) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(input, value)) return "Value " + input + " is not a number";
        if (inclusive ? value >= bound : value > bound) return "";
        return "Value " + input + " must be " + (inclusive ? ">= " : "> ") + CLI::detail::to_string(bound);
      },
      name);
}

}  // namespace

CLI::Validator IntAtLeast(int min) { return CLI::Range(min, std::numeric_limits<int>::max()); }
CLI::Validator NotNegative() { return RealAbove(0.0, true, "NUMBER >= 0"); }
CLI::Validator Positive() { return RealAbove(0.0, false, "NUMBER > 0"); }

void AddConfigOptions(CLI::App* command, ConfigOptions* options) {
  command->add_option("--config", options->path, "TOML config file (default: configs/aprl.toml)");
  command->add_option("--set", options->overrides, "override one key, e.g. --set droq.utd=10 (repeatable)")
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
