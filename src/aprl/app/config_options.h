// The --config and --set options shared by every subcommand that reads a config.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "aprl/train/config.h"

namespace aprl {

struct ConfigOptions {
  std::string path;                    // empty: configs/aprl.toml of the source tree
  std::vector<std::string> overrides;  // "section.key=value", applied in order after the file
  std::string scenario;                // empty: the preset's own scene; else configs/scenarios/<name>.toml
};

// Option checks whose messages give the real bounds (CLI11's own PositiveNumber prints the largest double,
// 309 digits): an integer in [min, 2147483647], and a real number that is >= 0 or > 0.
CLI::Validator IntAtLeast(int min);
CLI::Validator NotNegative();
CLI::Validator Positive();

// Adds --config FILE, --scenario NAME and the repeatable --set section.key=value to `command`.
void AddConfigOptions(CLI::App* command, ConfigOptions* options);

// The config the options describe (preset, then scenario, then overrides); throws InputError on any bad
// key or value or an unknown scenario.
Config LoadConfig(const ConfigOptions& options);

}  // namespace aprl
