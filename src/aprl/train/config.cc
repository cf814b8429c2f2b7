#include "aprl/train/config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "aprl/core/error.h"

namespace aprl {
namespace {

// Relations between limits keys (and with the learner's utd); each message names the keys and the way out.
void ValidateLimits(const Config& config) {
  const LimitsSettings& l = config.limits;
  if (!(l.start > 0.0)) {
    throw InputError("limits.start = " + std::to_string(l.start) +
                     " must be above 0: the policy needs some range to start from (default 0.35)");
  }
  if (!(l.end > 0.0)) {
    throw InputError("limits.end = " + std::to_string(l.end) + " must be above 0 (default 0.6)");
  }
  if (l.start > l.end) {
    throw InputError("limits.start = " + std::to_string(l.start) +
                     " exceeds limits.end = " + std::to_string(l.end) +
                     ": the soft limit grows from start to end; swap or equalise them");
  }
  if (l.min_restart > l.start) {
    throw InputError("limits.min_restart = " + std::to_string(l.min_restart) + " exceeds limits.start = " +
                     std::to_string(l.start) + ": a shrink would raise the limit; use at most limits.start");
  }
  if (!(l.shrink_factor > 0.0)) {
    throw InputError("limits.shrink_factor must be above 0 (default 0.9): growth restarts from it × A");
  }
  const int utd = config.agent.learner().utd;
  if (l.reset_interval > 0 && l.reset_interval < utd) {
    throw InputError("limits.reset_interval = " + std::to_string(l.reset_interval) + " is below " +
                     config.agent.algorithm + ".utd = " + std::to_string(utd) +
                     ": the networks would be re-initialised every step; raise it, or 0 turns resets off");
  }
}

// The DroQ keys that lived in [agent] before the learners had sections of their own.
constexpr const char* kMovedDroqKeys[] = {"utd",
                                          "batch_size",
                                          "actor_hidden",
                                          "critic_hidden",
                                          "actor_lr",
                                          "critic_lr",
                                          "temperature_lr",
                                          "tau",
                                          "critic_dropout",
                                          "critic_layer_norm",
                                          "critic_grad_clip"};

// A file written before the second learner (a run folder's config.toml, a user's preset) has DroQ's keys in
// [agent] and no [droq], [crossq] or agent.algorithm: they mean DroQ's, so they move to [droq]. In a file of
// the new layout they stay and are refused as unknown keys.
void UpgradeLearnerKeys(toml::table& document) {
  toml::table* agent = document["agent"].as_table();
  if (agent == nullptr || agent->contains("algorithm") || document.contains("droq") ||
      document.contains("crossq"))
    return;
  toml::table droq;
  for (const char* key : kMovedDroqKeys) {
    if (toml::node* node = agent->get(key)) {
      droq.insert(key, *node);
      agent->erase(key);
    }
  }
  if (!droq.empty()) document.insert("droq", std::move(droq));
}

// Keys whose default changed after run folders were written without them: such a run ran with the value
// given here. A preset or a user's file that lacks one gets today's default.
const std::vector<std::pair<std::string, std::string>> kOldMeanings = {
    {"task.hold_heading", "false"}, {"task.path_lookahead", "0.0"},   {"limits.shrink_cooldown", "0"},
    {"limits.recovery_steps", "0"}, {"reward.lateral_weight", "0.0"}, {"agent.matmul", "'eigen'"},
    {"limits.fit_steps", "0"},      {"limits.level_shift", "0.0"},    {"eval.select_policy", "false"}};

void KeepOldMeanings(toml::table& document) {
  for (const auto& [key, value] : kOldMeanings) {
    const size_t dot = key.find('.');
    toml::table* section = document.emplace(key.substr(0, dot), toml::table{}).first->second.as_table();
    if (!section->contains(key.substr(dot + 1)))
      section->insert(key.substr(dot + 1), *toml::parse("v = " + value).get("v"));
  }
}

// A --set of one learner's key while the other learner is chosen would change nothing: refused.
void CheckLearnerOverride(const std::string& item, const std::string& key, const std::string& algorithm) {
  const std::string section = key.substr(0, key.find('.'));
  if (std::find(kAlgorithms.begin(), kAlgorithms.end(), section) == kAlgorithms.end() || section == algorithm)
    return;
  throw InputError("--set " + item + ": " + key + " is a key of the " + section +
                   " learner, but agent.algorithm is '" + algorithm + "'; add --set agent.algorithm=" +
                   section + " to use " + section + ", or set " + algorithm + key.substr(section.size()));
}

}  // namespace

void ApplyConfigFile(const std::filesystem::path& path, Config& config) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError("config file " + path.string() +
                     " does not exist (pass --config with a TOML file, "
                     "for example configs/aprl.toml)");
  }
  // Read once: the text is both parsed and checked for a run folder's header.
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("config file " + path.string() + " cannot be read");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  toml::table document;
  try {
    document = toml::parse(text, path.string());
  } catch (const toml::parse_error& e) {
    throw InputError("config file " + path.string() + " line " + std::to_string(e.source().begin.line) +
                     ": " + std::string(e.description()));
  }
  UpgradeLearnerKeys(document);
  if (text.starts_with(kResolvedConfigHeader)) KeepOldMeanings(document);
  BuildSchema(config).Apply(document, path.string());
}

Config LoadConfig(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  return LoadConfigLayers(path.empty() ? std::vector<std::filesystem::path>{} : std::vector{path}, overrides);
}

Config LoadConfigLayers(const std::vector<std::filesystem::path>& files,
                        const std::vector<std::string>& overrides) {
  Config config;
  for (const std::filesystem::path& path : files) ApplyConfigFile(path, config);
  const ConfigSchema schema = BuildSchema(config);
  for (const std::string& item : overrides) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--set " + item + ": expected section.key=value, for example --set droq.utd=10");
    }
    const std::string key = item.substr(0, eq);
    const std::string text = item.substr(eq + 1);
    // The value is read as TOML; text that is not a TOML value is taken as a string (paths, names).
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + text);
    } catch (const toml::parse_error&) {
      parsed = toml::table{{"v", text}};
    }
    schema.Set(key, *parsed.get("v"), "--set " + item);
  }
  for (const std::string& item : overrides)
    CheckLearnerOverride(item, item.substr(0, item.find('=')), config.agent.algorithm);
  ValidateConfig(config);
  return config;
}

void ValidateConfig(const Config& config) {
  const double substeps = config.robot.control_dt / config.sim.physics_dt;
  if (std::abs(substeps - std::round(substeps)) > 1e-6) {
    throw InputError("robot.control_dt = " + std::to_string(config.robot.control_dt) +
                     " is not a multiple of sim.physics_dt = " + std::to_string(config.sim.physics_dt) +
                     "; choose values whose ratio is a whole number (defaults 0.05 and 0.002)");
  }
  if (config.task.filter_cutoff_hz >= 0.5 / config.robot.control_dt) {
    throw InputError("task.filter_cutoff_hz = " + std::to_string(config.task.filter_cutoff_hz) +
                     " must be below the Nyquist frequency 1 / (2 robot.control_dt) = " +
                     std::to_string(0.5 / config.robot.control_dt) + " Hz; 0 turns the filter off");
  }
  if (config.safety.updates_per_step > config.agent.learner().utd) {
    throw InputError("safety.updates_per_step = " + std::to_string(config.safety.updates_per_step) +
                     " exceeds " + config.agent.algorithm +
                     ".utd = " + std::to_string(config.agent.learner().utd) +
                     ": the safety critic trains on the agent's batch, one slice per update; lower it");
  }
  ValidateLimits(config);
  config.agent.critic_matmul();  // a oneDNN kernel in a build without oneDNN is refused here, before any file
  if (config.eval.max_seconds < config.eval.seconds) {
    throw InputError("eval.max_seconds = " + std::to_string(config.eval.max_seconds) +
                     " is below eval.seconds = " + std::to_string(config.eval.seconds) +
                     ": an episode lasts at least the velocity window; raise eval.max_seconds (default 60)");
  }
  const size_t state_size = static_cast<size_t>(config.real.state_size);
  if (state_size != go1::kStateSize && state_size != go1::kStateSizeShort) {
    throw InputError("real.state_size = " + std::to_string(state_size) + " is not a Go1 state length: use " +
                     std::to_string(go1::kStateSize) + " (the default) or " +
                     std::to_string(go1::kStateSizeShort));
  }
  if (config.real.velocity_source == "odometry" && config.real.odometry_port == 0) {
    throw InputError(
        "real.velocity_source = \"odometry\" needs real.odometry_port (1-65535): the UDP port the tracker's "
        "odometry stream arrives on (docs/real_robot.md, \"Odometry\"); or use real.velocity_source = "
        "\"estimator\"");
  }
}

std::string ConfigToToml(const Config& config) {
  Config copy = config;
  return BuildSchema(copy).ToToml();
}

std::filesystem::path DefaultConfigPath() {
  return std::filesystem::path(APRL_SOURCE_DIR) / "configs/aprl.toml";
}

std::filesystem::path ResolveDataPath(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || std::filesystem::exists(p)) return p;
  return std::filesystem::path(APRL_SOURCE_DIR) / p;
}

}  // namespace aprl
