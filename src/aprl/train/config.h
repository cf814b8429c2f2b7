// The whole configuration of a run: every module's settings, loaded from TOML with --set overrides.
// A run folder keeps the resolved config as config.toml, which loads back to the identical Config.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "aprl/agent/agent_settings.h"
#include "aprl/agent/safety_settings.h"
#include "aprl/eval/eval_settings.h"
#include "aprl/limits/limits_settings.h"
#include "aprl/robot/robot.h"
#include "aprl/robot/sim_settings.h"
#include "aprl/task/task_settings.h"
#include "aprl/train/config_schema.h"
#include "aprl/train/real_settings.h"
#include "aprl/train/train_settings.h"

namespace aprl {

// The first line of a run folder's config.toml (WriteRunConfig): such a file lists every key its aprl knew.
inline constexpr char kResolvedConfigHeader[] = "# Resolved config of this run";

struct RunSettings {
  int seed = 0;  // every generator of the run is derived from it
};

struct Config {
  RunSettings run;
  RobotSettings robot;
  SimSettings sim;
  TaskSettings task;
  RewardSettings reward;
  AgentSettings agent;
  LimitsSettings limits;
  SafetySettings safety;
  TrainSettings train;
  EvalSettings eval;
  RealSettings real;  // `aprl robot` only
};

// The key table bound to `config`'s fields (the schema holds pointers into it).
ConfigSchema BuildSchema(Config& config);

// Built-in defaults, then the file at `path` (if not empty), then each "section.key=value" override.
// Throws InputError naming the file or override, the key and the allowed values.
Config LoadConfig(const std::filesystem::path& path, const std::vector<std::string>& overrides);
// The same with several files applied in order (a preset, then a scenario), then the overrides.
Config LoadConfigLayers(const std::vector<std::filesystem::path>& files,
                        const std::vector<std::string>& overrides);
// Applies the keys of the TOML file at `path` to `config` (keys it lacks keep their values; in a run folder's
// config.toml, a key added later whose default changed keeps its old meaning); InputError naming the file on
// a missing file, bad syntax, unknown key or bad value. Does not validate relations.
void ApplyConfigFile(const std::filesystem::path& path, Config& config);

// Checks relations between keys (e.g. the control period is a multiple of the physics step).
void ValidateConfig(const Config& config);

// The resolved config as a TOML document with one comment per key.
std::string ConfigToToml(const Config& config);

// The default preset shipped in the source tree (configs/aprl.toml).
std::filesystem::path DefaultConfigPath();

// A path from a config (scene file, asset): absolute, relative to the working folder if it exists there,
// else relative to the source tree.
std::filesystem::path ResolveDataPath(const std::string& path);

}  // namespace aprl
