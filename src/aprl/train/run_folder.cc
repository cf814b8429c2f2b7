#include "aprl/train/run_folder.h"

#include <fstream>
#include <system_error>

#include "aprl/core/atomic_file.h"
#include "aprl/core/error.h"

namespace aprl {
namespace {

constexpr const char* kRunFiles[] = {kRunConfigFile, kMetricsFile, kSummaryFile, "checkpoints",
                                     kFinalFolder,   kEvalFolder,  kVideoFolder};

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
  const std::string text = "# Resolved config of this run: `aprl train --config " +
                           (dir / kRunConfigFile).string() + "` repeats it.\n\n" + ConfigToToml(config);
  WriteFileAtomically(dir / kRunConfigFile, text);
}

void AddToSummary(const std::filesystem::path& dir, const std::string& key, const nlohmann::json& value) {
  nlohmann::json summary = ReadJsonFile(dir / kSummaryFile).value_or(nlohmann::json::object());
  if (!summary.is_object()) summary = nlohmann::json::object();
  summary[key] = value;
  WriteJsonFile(dir / kSummaryFile, summary);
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
