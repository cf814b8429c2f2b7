#include "aprl/train/sweep.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#include "aprl/core/error.h"
#include "aprl/train/config.h"
#include "aprl/train/run_folder.h"

namespace aprl {
namespace {

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.push_back("");
  return parts;
}

int ParseSeed(const std::string& text, const std::string& whole) {
  size_t used = 0;
  int seed = -1;
  try {
    seed = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || seed < 0) {
    throw InputError("--seeds '" + whole + "': '" + text +
                     "' is not a seed; write non-negative integers and ranges, e.g. 0-4 or 0,2,7");
  }
  return seed;
}

std::string PresetList() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(ResolveDataPath("configs"))) {
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

std::filesystem::path PresetPath(const std::string& method) {
  const std::filesystem::path path =
      std::filesystem::absolute(ResolveDataPath("configs/" + method + ".toml"));
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError("unknown method '" + method + "' (no configs/" + method + ".toml); choose from " +
                     PresetList());
  }
  return path;
}

// The overrides every run of the grid gets, in the order `aprl train` applies them.
std::vector<std::string> RunOverrides(const SweepGrid& grid) {
  std::vector<std::string> overrides = {"agent.threads=" + std::to_string(grid.threads_per_job)};
  if (grid.steps > 0) overrides.push_back("train.steps=" + std::to_string(grid.steps));
  overrides.insert(overrides.end(), grid.overrides.begin(), grid.overrides.end());
  return overrides;
}

nlohmann::json GridJson(const SweepGrid& grid) {
  return {{"methods", grid.methods},
          {"seeds", grid.seeds},
          {"steps", grid.steps},
          {"overrides", grid.overrides},
          {"threads_per_job", grid.threads_per_job}};
}

SweepGrid GridFromJson(const nlohmann::json& j) {
  SweepGrid grid;
  grid.methods = j.at("methods").get<std::vector<std::string>>();
  grid.seeds = j.at("seeds").get<std::vector<int>>();
  grid.steps = j.at("steps").get<int>();
  grid.overrides = j.at("overrides").get<std::vector<std::string>>();
  grid.threads_per_job = j.at("threads_per_job").get<int>();
  return grid;
}

}  // namespace

std::vector<int> ParseSeeds(const std::string& text) {
  if (text.empty()) throw InputError("--seeds is empty; write e.g. 0-4 or 0,2,7");
  std::vector<int> seeds;
  for (const std::string& part : Split(text, ',')) {
    const size_t dash = part.find('-');
    const int first = ParseSeed(part.substr(0, dash), text);
    const int last = dash == std::string::npos ? first : ParseSeed(part.substr(dash + 1), text);
    if (last < first) throw InputError("--seeds '" + text + "': range " + part + " runs backwards");
    for (int seed = first; seed <= last; ++seed) {
      if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) seeds.push_back(seed);
    }
  }
  return seeds;
}

std::vector<std::string> ParseMethods(const std::string& text) {
  std::vector<std::string> methods;
  for (const std::string& method : Split(text, ',')) {
    if (method.empty()) throw InputError("--methods '" + text + "': empty method name");
    // A method names a preset, configs/<method>.toml, and its runs' folders: a path would reach elsewhere.
    const bool name = std::all_of(method.begin(), method.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    if (!name) {
      throw InputError("--methods '" + text + "': '" + method +
                       "' is not a preset name (letters, digits, _ and -); choose from " + PresetList());
    }
    if (std::find(methods.begin(), methods.end(), method) != methods.end()) {
      throw InputError("--methods '" + text + "': " + method + " is listed twice");
    }
    methods.push_back(method);
  }
  return methods;
}

Sweep Sweep::Create(const std::filesystem::path& dir, const SweepGrid& grid) {
  if (grid.methods.empty() || grid.seeds.empty()) {
    throw InputError("a sweep needs at least one method (--methods) and one seed (--seeds)");
  }
  for (const auto& method : grid.methods) LoadConfig(PresetPath(method), RunOverrides(grid));
  if (std::filesystem::exists(dir / kSweepFile)) {
    Sweep existing = Open(dir);
    if (GridJson(existing.grid_) != GridJson(grid)) {
      throw InputError(dir.string() + " holds a sweep with another grid (" + GridJson(existing.grid_).dump() +
                       "); repeat its options (or give only --out to continue it), or choose a new --out");
    }
    return existing;
  }
  std::error_code error;
  std::filesystem::create_directories(dir / kSweepLogFolder, error);
  if (error) throw InputError("cannot create sweep folder " + dir.string() + ": " + error.message());
  Sweep sweep;
  sweep.dir_ = dir;
  sweep.grid_ = grid;
  for (const auto& method : grid.methods) {
    for (int seed : grid.seeds) sweep.runs_.push_back(SweepRun{.method = method, .seed = seed});
  }
  sweep.Save();
  return sweep;
}

Sweep Sweep::Open(const std::filesystem::path& dir) {
  const auto j = ReadJsonFile(dir / kSweepFile);
  if (!j) {
    throw InputError("no readable " + (dir / kSweepFile).string() +
                     "; start a sweep there with --methods and --seeds");
  }
  Sweep sweep;
  sweep.dir_ = dir;
  try {
    sweep.grid_ = GridFromJson(j->at("grid"));
    for (const auto& r : j->at("runs")) {
      SweepRun run{.method = r.at("method").get<std::string>(),
                   .seed = r.at("seed").get<int>(),
                   .state = r.at("state").get<std::string>()};
      if (r.contains("exit_code")) run.exit_code = r.at("exit_code").get<int>();
      sweep.runs_.push_back(run);
    }
    sweep.slurm_job_ = j->value("slurm_job", "");
  } catch (const nlohmann::json::exception& e) {
    throw InputError((dir / kSweepFile).string() + " is damaged (" + e.what() + ")");
  }
  return sweep;
}

std::filesystem::path Sweep::LogFile(size_t index) const {
  return dir_ / kSweepLogFolder / (runs_.at(index).name() + ".log");
}

std::vector<std::string> Sweep::TaskCommand(size_t index, const std::string& binary) const {
  const std::filesystem::path folder = RunFolder(index);
  if (std::filesystem::exists(folder / kRunConfigFile)) return {binary, "resume", "--run", folder.string()};
  const SweepRun& run = runs_.at(index);
  std::vector<std::string> command = {binary,     "train",
                                      "--config", PresetPath(run.method).string(),
                                      "--seed",   std::to_string(run.seed),
                                      "--out",    folder.string()};
  for (const auto& override : RunOverrides(grid_)) {
    command.push_back("--set");
    command.push_back(override);
  }
  return command;
}

void Sweep::SetState(size_t index, const std::string& state, std::optional<int> exit_code) {
  runs_.at(index).state = state;
  runs_.at(index).exit_code = exit_code;
  Save();
}

void Sweep::SetSlurmJob(const std::string& job_id) {
  slurm_job_ = job_id;
  Save();
}

void Sweep::Save() const {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& run : runs_) {
    nlohmann::json r = {
        {"name", run.name()}, {"method", run.method}, {"seed", run.seed}, {"state", run.state}};
    if (run.exit_code) r["exit_code"] = *run.exit_code;
    runs.push_back(r);
  }
  nlohmann::json j = {{"grid", GridJson(grid_)}, {"runs", runs}};
  if (!slurm_job_.empty()) j["slurm_job"] = slurm_job_;
  WriteJsonFile(dir_ / kSweepFile, j);
}

}  // namespace aprl
