// `aprl sweep`: run a grid of methods × seeds with a local process pool or as a Slurm job array, and show a
// sweep's progress from its files.
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "aprl/app/commands.h"
#include "aprl/app/config_options.h"
#include "aprl/app/stop_signal.h"
#include "aprl/core/child_process.h"
#include "aprl/core/error.h"
#include "aprl/train/run_progress.h"
#include "aprl/train/slurm_script.h"
#include "aprl/train/sweep.h"
#include "aprl/train/sweep_pool.h"

namespace aprl {
namespace {

struct SweepOptions {
  std::string methods, seeds, out, status;
  int steps = 0;
  std::vector<std::string> overrides;
  int jobs = 0;
  int threads_per_job = 1;
  bool slurm = false, dry_run = false;
  SlurmSettings slurm_settings;
  int task = -1;
};

std::string ThisBinary() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string("aprl") : self.string();
}

std::string Fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

std::string Duration(double seconds) {
  if (seconds < 120) return Fixed(seconds, 0) + " s";
  if (seconds < 7200) return Fixed(seconds / 60, 1) + " min";
  return Fixed(seconds / 3600, 1) + " h";
}

void PrintStatus(const Sweep& sweep) {
  const SweepGrid& grid = sweep.grid();
  std::printf("sweep %s: %zu runs (%zu methods x %zu seeds)%s\n", sweep.dir().c_str(), sweep.runs().size(),
              grid.methods.size(), grid.seeds.size(),
              sweep.slurm_job().empty() ? "" : (", Slurm job " + sweep.slurm_job()).c_str());
  std::printf("%-24s %-10s %-17s %6s %8s %9s %12s  %s\n", "run", "state", "step", "falls", "v (m/s)", "wall",
              "updated", "last local exit");
  int finished = 0;
  for (size_t i = 0; i < sweep.runs().size(); ++i) {
    const RunProgress p = ReadRunProgress(sweep.RunFolder(i));
    const SweepRun& run = sweep.runs()[i];
    finished += p.state == RunProgress::State::kFinished ? 1 : 0;
    const std::string step = p.state == RunProgress::State::kPending
                                 ? "-"
                                 : std::to_string(p.step) + "/" + std::to_string(p.total_steps);
    const std::string updated =
        p.state == RunProgress::State::kPending ? "-" : Duration(p.seconds_since_update) + " ago";
    const std::string exit = run.exit_code ? run.state + " (" + std::to_string(*run.exit_code) + ")" : "-";
    std::printf("%-24s %-10s %-17s %6lld %8s %9s %12s  %s\n", run.name().c_str(), StateName(p.state).c_str(),
                step.c_str(), static_cast<long long>(p.falls), Fixed(p.forward_velocity, 2).c_str(),
                Duration(p.wall_seconds).c_str(), updated.c_str(), exit.c_str());
    if (!p.problem.empty()) std::printf("  %s\n", p.problem.c_str());
  }
  std::printf("%d of %zu runs finished\n", finished, sweep.runs().size());
}

// Replaces this process with the ordinary `aprl train` / `aprl resume` of run `task` (a Slurm array task).
void RunTask(const Sweep& sweep, int task) {
  if (task >= static_cast<int>(sweep.runs().size())) {
    throw InputError("--task " + std::to_string(task) + ": the sweep has " +
                     std::to_string(sweep.runs().size()) + " runs (tasks 0-" +
                     std::to_string(sweep.runs().size() - 1) + ")");
  }
  ExecProgram(sweep.TaskCommand(task, ThisBinary()));
}

Sweep CreateOrOpen(const SweepOptions& o) {
  if (o.methods.empty() && o.seeds.empty()) return Sweep::Open(o.out);
  if (o.methods.empty() || o.seeds.empty()) {
    throw InputError("give both --methods and --seeds to start a sweep (or neither, to continue " + o.out +
                     ")");
  }
  SweepGrid grid;
  grid.methods = ParseMethods(o.methods);
  grid.seeds = ParseSeeds(o.seeds);
  grid.steps = o.steps;
  grid.overrides = o.overrides;
  grid.threads_per_job = o.threads_per_job;
  return Sweep::Create(o.out, grid);
}

int Run(const SweepOptions& o) {
  if (!o.status.empty()) {
    PrintStatus(Sweep::Open(o.status));
    return 0;
  }
  if (o.out.empty()) throw InputError("--out is required: the sweep folder, e.g. sweeps/NAME");
  if (o.task >= 0) RunTask(Sweep::Open(o.out), o.task);
  Sweep sweep = CreateOrOpen(o);
  if (o.slurm) {
    SlurmSettings settings = o.slurm_settings;
    settings.binary = ThisBinary();
    const std::filesystem::path script = WriteSlurmScript(sweep, settings);
    std::cout << "wrote " << script.string() << "\n";
    if (o.dry_run) return 0;
    const std::string job = SubmitSlurmScript(script);
    sweep.SetSlurmJob(job);
    std::cout << "submitted Slurm job " << job << " (" << sweep.runs().size()
              << " array tasks); progress: aprl sweep --status " << sweep.dir().string() << "\n";
    return 0;
  }
  PoolSettings pool;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  pool.jobs = o.jobs > 0 ? o.jobs : std::max(1, cores / sweep.grid().threads_per_job);
  pool.binary = ThisBinary();
  const PoolResult result = RunSweepLocally(sweep, pool, InstallStopSignals(),
                                            [](const std::string& line) { std::cerr << line << "\n"; });
  std::cout << result.finished << " of " << sweep.runs().size() << " runs finished";
  if (result.failed > 0) std::cout << ", " << result.failed << " failed (see " << kSweepLogFolder << "/)";
  std::cout << "\n";
  if (result.stopped) return 130;
  return result.failed > 0 ? 1 : 0;
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* command = app.add_subcommand("sweep", "Run methods x seeds locally or on Slurm; show progress");
  command->add_option("--methods", o->methods, "comma-separated presets, e.g. aprl,restricted,no_reg");
  command->add_option("--seeds", o->seeds, "seeds, e.g. 0-4 or 0,2,7");
  command->add_option("--steps", o->steps, "environment steps of every run (default: the preset's)")
      ->check(IntAtLeast(1));
  command->add_option("--set", o->overrides,
                      "override one key in every run, e.g. --set droq.utd=10 (repeatable)");
  command->add_option("--out", o->out, "sweep folder, e.g. sweeps/NAME (alone: continue the sweep there)");
  command->add_option("--jobs", o->jobs, "runs at the same time (default: cores / threads per job)")
      ->check(IntAtLeast(1));
  command->add_option("--threads-per-job", o->threads_per_job, "learner threads of each run (default 1)")
      ->check(CLI::Range(1, 256));
  command->add_flag("--slurm", o->slurm, "write sweep.sbatch (a job array) and submit it with sbatch");
  command->add_flag("--dry-run", o->dry_run, "with --slurm: only write the script");
  command->add_option("--time", o->slurm_settings.time,
                      "with --slurm: time limit per run (default 04:00:00)");
  command->add_option("--mem", o->slurm_settings.memory, "with --slurm: memory per run (default 4G)");
  command->add_option("--partition", o->slurm_settings.partition,
                      "with --slurm: partition (default: the cluster's)");
  command->add_option("--status", o->status, "show the progress of the sweep in this folder");
  command->add_option("--task", o->task, "run one run of --out's sweep (what each Slurm array task does)")
      ->check(IntAtLeast(0))
      ->group("");
  command->callback([o] {
    if (o->dry_run && !o->slurm) throw InputError("--dry-run goes with --slurm");
    const int code = Run(*o);
    if (code != 0) std::exit(code);
  });
}

}  // namespace aprl
