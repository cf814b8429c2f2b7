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
// The config of the run folder `run` with the scenario's keys applied, then the "section.key=value"
// overrides, validated. InputError when `run` is not a run folder or the scenario is unknown.
Config RunConfigInScenario(const std::filesystem::path& run, const std::string& name,
                           const std::vector<std::string>& overrides = {});

}  // namespace aprl
