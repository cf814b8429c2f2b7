// A sweep: the grid of methods × seeds expanded into run folders sweeps/NAME/<method>_s<seed>/, with
// sweeps/NAME/sweep.json recording the grid and each run's last known state. Every run is an ordinary
// `aprl train` (or `aprl resume` once its folder exists), so a sweep restarts where it stopped.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace aprl {

inline constexpr char kSweepFile[] = "sweep.json";
inline constexpr char kSweepLogFolder[] = "logs";  // one log per run: logs/<method>_s<seed>.log

struct SweepGrid {
  std::vector<std::string> methods;    // presets, configs/<method>.toml
  std::vector<int> seeds;              // run.seed values
  int steps = 0;                       // train.steps of every run; 0 keeps each preset's
  std::vector<std::string> overrides;  // "section.key=value" for every run, after the preset
  int threads_per_job = 1;             // agent.threads of every run
};

struct SweepRun {
  std::string method;
  int seed = 0;
  std::string state = "pending";  // as last seen by this machine: pending, running, finished, failed, stopped
  std::optional<int> exit_code{};  // of the last local attempt

  std::string name() const { return method + "_s" + std::to_string(seed); }
};

// "0-4", "0,2,7" or "0-2,5" as a list of distinct seeds in order; InputError on anything else.
std::vector<int> ParseSeeds(const std::string& text);
// "aprl,restricted" as a list; InputError for an empty name, a repeated one, or one that is not a preset
// name (letters, digits, _ and -: no path).
std::vector<std::string> ParseMethods(const std::string& text);

class Sweep {
 public:
  // Creates the sweep in `dir` (writing sweep.json), or opens the one there when its grid is the same.
  // Every method's preset is loaded with the overrides first, so a bad key fails before anything is
  // written. InputError when `dir` holds a sweep with another grid.
  static Sweep Create(const std::filesystem::path& dir, const SweepGrid& grid);
  // Opens the sweep in `dir`; InputError when there is no readable sweep.json.
  static Sweep Open(const std::filesystem::path& dir);

  const SweepGrid& grid() const { return grid_; }
  const std::vector<SweepRun>& runs() const { return runs_; }
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path RunFolder(size_t index) const { return dir_ / runs_.at(index).name(); }
  std::filesystem::path LogFile(size_t index) const;

  // The command line of run `index` for the `aprl` binary at `binary`: `train` when its folder holds no
  // run yet, else `resume`, decided now, so a re-executed (requeued) task continues its own run.
  std::vector<std::string> TaskCommand(size_t index, const std::string& binary) const;
  // Records the run's state (and exit code) in sweep.json.
  void SetState(size_t index, const std::string& state, std::optional<int> exit_code = std::nullopt);
  // Records the Slurm job that runs the sweep.
  void SetSlurmJob(const std::string& job_id);
  std::string slurm_job() const { return slurm_job_; }

 private:
  void Save() const;

  std::filesystem::path dir_;
  SweepGrid grid_;
  std::vector<SweepRun> runs_;
  std::string slurm_job_;
};

}  // namespace aprl
