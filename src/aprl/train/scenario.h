// The evaluation scenarios of DESIGN.md §5 (flat, ramp, mattress, grass, frozen_joint): each is a config
// layer, configs/scenarios/<name>.toml, that selects a scene and the scenario's task and evaluation keys.
// Every scenario file sets the same keys, so one scenario replaces another.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "aprl/train/config.h"

namespace aprl {

// The scenarios shipped in the source tree, sorted.
std::vector<std::string> ScenarioNames();
// configs/scenarios/<name>.toml; InputError listing the valid names when there is no such scenario.
std::filesystem::path ScenarioPath(const std::string& name);
// `config` with the scenario's keys applied, validated.
Config WithScenario(const Config& config, const std::string& name);

}  // namespace aprl
