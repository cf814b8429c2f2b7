// A run's folder: runs/NAME/ with config.toml (the resolved config), metrics.csv, summary.json,
// checkpoints/ and final/. Creating one refuses to overwrite an existing run unless forced.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "aprl/train/config.h"

namespace aprl {

inline constexpr char kRunConfigFile[] = "config.toml";
inline constexpr char kMetricsFile[] = "metrics.csv";
inline constexpr char kLimitsFile[] = "limits.csv";    // the soft limit's trace, a row per step (LimitsLog)
inline constexpr char kShrinksFile[] = "shrinks.csv";  // a row per shrink
inline constexpr char kSummaryFile[] = "summary.json";
inline constexpr char kFinalFolder[] = "final";

inline constexpr char kEvalFolder[] = "eval";     // evaluation results, one file per scenario
inline constexpr char kVideoFolder[] = "videos";  // clips of train.video_every
// A fine-tuning's start policy for train.finetune_anchor, written once when the fine-tuning begins.
inline constexpr char kAnchorFile[] = "finetune_anchor.safetensors";

// The default run folder: runs/<preset>_s<seed>, the preset being the config file's stem ("aprl"), or
// runs/<preset>_<scenario>_s<seed> for a run trained in a scenario.
std::filesystem::path DefaultRunFolder(const std::filesystem::path& config_path, int seed,
                                       const std::string& scenario = "");
// Makes `dir` a fresh run folder holding config.toml. A folder that already holds a run (config.toml,
// metrics or checkpoints) is refused with InputError unless `force`, in which case its run files are removed.
void CreateRunFolder(const std::filesystem::path& dir, const Config& config, bool force);
// (Re)writes the run's config.toml, e.g. when a resume extends the run.
void WriteRunConfig(const std::filesystem::path& dir, const Config& config);
// Sets `key` of the run's summary.json (creating the file if needed), e.g. the final evaluation.
void AddToSummary(const std::filesystem::path& dir, const std::string& key, const nlohmann::json& value);
// Publishes the run's final/ whole (core/folder_manifest.h): write(folder) fills a temporary sibling, a
// manifest of the files and `step` is added, and it replaces final/ in one rename. What an interrupted one
// left behind is cleared first.
void WriteFinalFolder(const std::filesystem::path& dir, int64_t step,
                      const std::function<void(const std::filesystem::path&)>& write);
// Why the run in `dir` with `config` is not complete, or nullopt when it is. Complete means: final/ checks
// out against its manifest, and summary.json reports train.steps steps and, when train.eval_seconds > 0, the
// end-of-training evaluation. A run killed or out of disk space during its ending is not complete.
std::optional<std::string> IncompleteEnding(const std::filesystem::path& dir, const Config& config);
// Writes `value` to dir/eval/<name>.json (atomically), e.g. an evaluation in a scenario.
void WriteEvalResult(const std::filesystem::path& dir, const std::string& name, const nlohmann::json& value);
// Writes `value` as indented JSON to `path` in one atomic step.
void WriteJsonFile(const std::filesystem::path& path, const nlohmann::json& value);
// The JSON in `path`, or nullopt when the file is missing or not valid JSON.
std::optional<nlohmann::json> ReadJsonFile(const std::filesystem::path& path);
// The config a run was started with; InputError naming the folder when it is not a run.
Config LoadRunConfig(const std::filesystem::path& dir, const std::vector<std::string>& overrides = {});

}  // namespace aprl
