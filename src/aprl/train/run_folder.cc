#include "aprl/train/run_folder.h"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "aprl/core/atomic_file.h"
#include "aprl/core/error.h"
#include "aprl/core/folder_manifest.h"

namespace aprl {
namespace {

constexpr char kFinalFormat[] = "aprl-final-1";
// final/ while it is written, and the one it replaces meanwhile (both cleared by the next WriteFinalFolder).
constexpr char kFinalTemporary[] = ".tmp_final";
constexpr char kFinalAside[] = ".tmp_old_final";

constexpr const char* kRunFiles[] = {kRunConfigFile, kMetricsFile, kLimitsFile, kShrinksFile, kSummaryFile,
                                     "checkpoints",  kFinalFolder, kEvalFolder, kVideoFolder};

bool HoldsRun(const std::filesystem::path& dir) {
  for (const char* name : kRunFiles) {
    if (std::filesystem::exists(dir / name)) return true;
  }
  return false;
}

}  // namespace

std::filesystem::path DefaultRunFolder(const std::filesystem::path& config_path, int seed,
                                       const std::string& scenario) {
  const std::string preset = config_path.empty() ? "aprl" : config_path.stem().string();
  const std::string name = scenario.empty() ? preset : preset + "_" + scenario;
  return std::filesystem::path("runs") / (name + "_s" + std::to_string(seed));
}

void CreateRunFolder(const std::filesystem::path& dir, const Config& config, bool force) {
  if (HoldsRun(dir)) {
    if (!force) {
      throw InputError("run folder " + dir.string() +
                       " already holds a run; continue it with `aprl resume --run " + dir.string() +
                       "`, choose another --out, or pass --force to replace it");
    }
    for (const char* name : kRunFiles) std::filesystem::remove_all(dir / name);
  }
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw InputError("cannot create run folder " + dir.string() + ": " + error.message());
  WriteRunConfig(dir, config);
}

void WriteRunConfig(const std::filesystem::path& dir, const Config& config) {
  const std::string text = std::string(kResolvedConfigHeader) + ": `aprl train --config " +
                           (dir / kRunConfigFile).string() + "` repeats it.\n\n" + ConfigToToml(config);
  WriteFileAtomically(dir / kRunConfigFile, text);
}

void AddToSummary(const std::filesystem::path& dir, const std::string& key, const nlohmann::json& value) {
  nlohmann::json summary = ReadJsonFile(dir / kSummaryFile).value_or(nlohmann::json::object());
  if (!summary.is_object()) summary = nlohmann::json::object();
  summary[key] = value;
  WriteJsonFile(dir / kSummaryFile, summary);
}

void WriteFinalFolder(const std::filesystem::path& dir, int64_t step,
                      const std::function<void(const std::filesystem::path&)>& write) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(kFinalTemporary) || name.starts_with(kFinalAside))
      std::filesystem::remove_all(entry);
  }
  if (error) throw std::runtime_error("cannot list " + dir.string() + ": " + error.message());
  const std::string pid = std::to_string(::getpid());
  PublishFolder({.destination = dir / kFinalFolder,
                 .temporary = dir / (std::string(kFinalTemporary) + "_" + pid),
                 .aside = dir / (std::string(kFinalAside) + "_" + pid)},
                {{"format", kFinalFormat}, {"step", step}}, write, "the final networks");
}

std::optional<std::string> IncompleteEnding(const std::filesystem::path& dir, const Config& config) {
  const std::filesystem::path summary_path = dir / kSummaryFile;
  const std::optional<nlohmann::json> summary = ReadJsonFile(summary_path);
  if (!summary || !summary->is_object()) return summary_path.string() + " is missing or unreadable";
  const int64_t steps = summary->value("steps", int64_t{0});
  if (steps < config.train.steps) {
    return summary_path.string() + " reports " + std::to_string(steps) + " of " +
           std::to_string(config.train.steps) + " steps";
  }
  if (config.train.eval_seconds > 0 && !summary->contains("eval"))
    return summary_path.string() + " has no end-of-training evaluation";
  if (auto problem = FolderProblem(dir / kFinalFolder, kFinalFormat))
    return (dir / kFinalFolder).string() + ": " + *problem;
  return std::nullopt;
}

void WriteEvalResult(const std::filesystem::path& dir, const std::string& name, const nlohmann::json& value) {
  std::error_code error;
  std::filesystem::create_directories(dir / kEvalFolder, error);
  if (error) throw InputError("cannot create " + (dir / kEvalFolder).string() + ": " + error.message());
  WriteJsonFile(dir / kEvalFolder / (name + ".json"), value);
}

void WriteJsonFile(const std::filesystem::path& path, const nlohmann::json& value) {
  const std::string text = value.dump(2) + "\n";
  WriteFileAtomically(path, text);
}

std::optional<nlohmann::json> ReadJsonFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  nlohmann::json value = nlohmann::json::parse(in, nullptr, false);
  if (value.is_discarded()) return std::nullopt;
  return value;
}

Config LoadRunConfig(const std::filesystem::path& dir, const std::vector<std::string>& overrides) {
  if (!std::filesystem::is_regular_file(dir / kRunConfigFile)) {
    throw InputError(dir.string() + " is not a run folder (no " + kRunConfigFile +
                     "); pass the folder that " + "`aprl train --out` wrote");
  }
  return LoadConfig(dir / kRunConfigFile, overrides);
}

}  // namespace aprl
