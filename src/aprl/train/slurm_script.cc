#include "aprl/train/slurm_script.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <regex>

#include "aprl/core/atomic_file.h"
#include "aprl/core/error.h"

namespace aprl {
namespace {

std::string Quoted(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void CheckSettings(const SlurmSettings& settings) {
  if (!std::regex_match(settings.time, std::regex(R"((\d+-)?\d+(:\d\d){0,2})"))) {
    throw InputError("--time '" + settings.time + "' is not a Slurm time; write e.g. 04:00:00 or 1-00:00:00");
  }
  if (!std::regex_match(settings.memory, std::regex(R"(\d+[KMGT]?)"))) {
    throw InputError("--mem '" + settings.memory + "' is not a Slurm memory size; write e.g. 4G or 8000M");
  }
}

}  // namespace

std::string SlurmScript(const Sweep& sweep, const SlurmSettings& settings) {
  const std::filesystem::path dir = std::filesystem::absolute(sweep.dir());
  const size_t n = sweep.runs().size();
  std::string s = "#!/bin/bash\n";
  s += "# aprl sweep " + dir.filename().string() + ": " + std::to_string(n) +
       " runs, one array task each (written by `aprl sweep --slurm`).\n";
  s += "# Requeue-safe: a task trains its run, or resumes it from its newest checkpoint when the folder\n";
  s += "# already holds it, and a finished run ends at once. Submitting this file again continues the "
       "sweep.\n";
  s += "#SBATCH --job-name=aprl-" + dir.filename().string() + "\n";
  s += "#SBATCH --array=0-" + std::to_string(n - 1) + "\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(sweep.grid().threads_per_job) + "\n";
  s += "#SBATCH --time=" + settings.time + "\n";
  s += "#SBATCH --mem=" + settings.memory + "\n";
  if (!settings.partition.empty()) s += "#SBATCH --partition=" + settings.partition + "\n";
  s += "#SBATCH --chdir=" + dir.string() + "\n";
  s += "#SBATCH --output=" + (dir / kSweepLogFolder / "slurm_%A_%a.log").string() + "\n";
  s += "#SBATCH --open-mode=append\n";
  s += "#SBATCH --requeue\n";
  s += "exec " + Quoted(settings.binary) + " sweep --out " + Quoted(dir.string()) +
       " --task \"$SLURM_ARRAY_TASK_ID\"\n";
  return s;
}

std::filesystem::path WriteSlurmScript(const Sweep& sweep, const SlurmSettings& settings) {
  CheckSettings(settings);
  const std::filesystem::path path = sweep.dir() / kSlurmScriptFile;
  const std::string text = SlurmScript(sweep, settings);
  WriteFileAtomically(path, text);
  std::filesystem::permissions(path, std::filesystem::perms::owner_exec, std::filesystem::perm_options::add);
  return path;
}

std::string SubmitSlurmScript(const std::filesystem::path& script) {
  const std::string command = "sbatch --parsable " + Quoted(script.string()) + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw InputError("cannot run sbatch");
  std::string output;
  std::array<char, 512> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  std::smatch id;
  // --parsable prints "<id>" or "<id>;<cluster>", possibly after warning lines
  if (status != 0 || !std::regex_search(output, id, std::regex(R"((?:^|\n)(\d+)(?:;|\s|$))"))) {
    throw InputError("sbatch refused " + script.string() + ": " + output +
                     "(the script stays there; fix the cluster settings or options and submit it again)");
  }
  return id[1].str();
}

}  // namespace aprl
