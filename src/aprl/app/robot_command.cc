// `aprl robot`: real-time training on the Go1 (or `aprl emulate-go1`) over the low-level UDP link.
#include <poll.h>
#include <unistd.h>

#include <iostream>
#include <memory>

#include "aprl/app/commands.h"
#include "aprl/app/config_options.h"
#include "aprl/app/stop_signal.h"
#include "aprl/core/error.h"
#include "aprl/robot/go1/go1_probe.h"
#include "aprl/train/real_time_trainer.h"
#include "aprl/train/run_folder.h"

namespace aprl {
namespace {

void Log(const std::string& line) { std::cerr << line << "\n"; }

struct RobotOptions {
  ConfigOptions config;
  std::string host;
  int port = 0;
  int local_port = -1;
  int steps = 0;
  int seed = -1;
  std::string out;
  bool out_given = false;  // --out '' is refused, not taken as the default folder
  std::string resume;
  bool force = false;
  RealTimeOptions real_time;
  bool probe = false;
  double probe_seconds = 5.0;
};

// Waits for a line on standard input while watching `stop`; false at end of input or on a stop.
bool WaitForEnter(const std::string& request, const std::atomic<bool>& stop) {
  std::cerr << "\n" << request << " (Ctrl-C stops the run) ..." << std::endl;
  while (!stop.load()) {
    pollfd input{STDIN_FILENO, POLLIN, 0};
    if (poll(&input, 1, 200) <= 0) continue;
    std::string line;
    return static_cast<bool>(std::getline(std::cin, line));
  }
  return false;
}

std::vector<std::string> Overrides(const RobotOptions& o) {
  std::vector<std::string> overrides;
  if (!o.host.empty()) overrides.push_back("real.host=\"" + o.host + "\"");
  if (o.port > 0) overrides.push_back("real.port=" + std::to_string(o.port));
  if (o.local_port >= 0) overrides.push_back("real.local_port=" + std::to_string(o.local_port));
  if (o.steps > 0) overrides.push_back("train.steps=" + std::to_string(o.steps));
  if (o.seed >= 0) overrides.push_back("run.seed=" + std::to_string(o.seed));
  return overrides;
}

// --probe: listens to the robot without moving it and prints the verdict; exit 1 when something is wrong.
void Probe(const RobotOptions& o) {
  ConfigOptions options = o.config;
  if (options.path.empty()) options.path = ResolveDataPath("configs/go1_real.toml").string();
  for (const std::string& item : Overrides(o)) options.overrides.push_back(item);
  const Config config = LoadConfig(options);
  ProbeSettings settings;
  settings.robot_host = config.real.host;
  settings.robot_port = static_cast<uint16_t>(config.real.port);
  settings.local_port = static_cast<uint16_t>(config.real.local_port);
  settings.seconds = o.probe_seconds;
  std::cout << "probing the Go1 at " << settings.robot_host << ":" << settings.robot_port << " for "
            << settings.seconds << " s, sending idle commands only (no torque)" << std::endl;
  const ProbeReport report = ProbeGo1(settings);
  std::cout << report.Text();
  if (!report.ok()) std::exit(1);
}

void TrainOnRobot(const RobotOptions& o) {
  const RobotStopSignals signals = InstallRobotStopSignals();
  const std::atomic<bool>& stop = signals.stop;
  const bool resume = !o.resume.empty();
  std::filesystem::path run_dir;
  Config config;
  if (resume) {
    run_dir = o.resume;
    const int stored_steps = LoadRunConfig(run_dir).train.steps;
    if (o.steps > 0 && o.steps < stored_steps) {
      throw InputError("--steps " + std::to_string(o.steps) + " is below the run's train.steps (" +
                       std::to_string(stored_steps) +
                       "); --steps extends a run, it cannot shorten one. Nothing was changed");
    }
    config = LoadRunConfig(run_dir, Overrides(o));
  } else {
    ConfigOptions options = o.config;
    if (options.path.empty()) options.path = ResolveDataPath("configs/go1_real.toml").string();
    for (const std::string& item : Overrides(o)) options.overrides.push_back(item);
    config = LoadConfig(options);
    if (o.out_given && o.out.empty()) throw InputError("--out '': give a folder name, e.g. runs/NAME");
    run_dir = o.out.empty() ? DefaultRunFolder(options.path, config.run.seed) : std::filesystem::path(o.out);
  }
  // A run on the robot ends without the simulated evaluation of `aprl train`.
  config.train.eval_seconds = 0;
  auto prompt = [&stop](const std::string& request) { return WaitForEnter(request, stop); };
  RealTimeOptions options = o.real_time;
  options.skip_rest = &signals.skip_rest;
  RealTimeTrainer trainer(config, run_dir, Log, prompt, options, isatty(STDERR_FILENO) != 0);
  // The robot must answer before a new run folder is made, so a wrong address leaves nothing behind.
  trainer.Connect();
  if (resume) {
    const int64_t step = trainer.ResumeFromCheckpoint();
    // --host, --port, --local-port and --steps may change; written once the checkpoint has loaded
    WriteRunConfig(run_dir, config);
    if (step >= config.train.steps) {
      if (const std::optional<std::string> incomplete = IncompleteEnding(run_dir, config)) {
        Log("finishing the run's ending: " + *incomplete);
        trainer.Finish();
      }
      std::cout << "run complete at step " << step << "; pass --steps N to extend it\n";
      return;
    }
  } else {
    CreateRunFolder(run_dir, config, o.force);
  }
  Log("real-time training " + std::to_string(config.train.steps) + " steps on the Go1 at " +
      config.real.host + ":" + std::to_string(config.real.port) + " into " + run_dir.string());
  if (!trainer.Run(stop)) std::exit(130);
  std::cout << "run complete: " << run_dir.string() << " (metrics.csv, summary.json, final/)\n";
}

}  // namespace

void AddRobotCommand(CLI::App& app) {
  auto o = std::make_shared<RobotOptions>();
  CLI::App* command =
      app.add_subcommand("robot", "Train on the Go1 (or aprl emulate-go1) in real time over its UDP link");
  AddConfigOptions(command, &o->config);
  command->get_option("--config")->description("TOML config file (default: configs/go1_real.toml)");
  // the scene is the robot's own (or the emulator's --scenario)
  command->remove_option(command->get_option("--scenario"));
  command->add_option("--host", o->host, "the robot's address (sets real.host)");
  command->add_option("--port", o->port, "the robot's UDP port (sets real.port)")
      ->check(CLI::Range(1, 65535));
  command->add_option("--local-port", o->local_port, "our UDP port, 0: any free one (sets real.local_port)")
      ->check(CLI::Range(0, 65535));
  command->add_option("--steps", o->steps, "environment steps (sets train.steps)")->check(IntAtLeast(1));
  command->add_option("--seed", o->seed, "run seed (sets run.seed)")->check(IntAtLeast(0));
  command->add_option("--out", o->out, "run folder (default runs/go1_real_s<seed>)")
      ->each([o](const std::string&) { o->out_given = true; });
  command->add_option("--resume", o->resume, "continue the run in this folder from its newest checkpoint");
  command->add_flag("--force", o->force, "replace a run already in the --out folder");
  command->add_flag("--auto-reset", o->real_time.auto_reset,
                    "after a fall, wait for the robot to stand again (the emulator's --auto-reset) "
                    "instead of asking the operator");
  command->add_flag("--probe", o->probe,
                    "only listen to the robot (idle commands, no torque) and check its link and readings");
  command->add_option("--seconds", o->probe_seconds, "with --probe: how long to listen (default 5)")
      ->check(CLI::Range(0.1, 3600.0));
  command->callback([o] {
    if (o->probe) {
      if (!o->resume.empty() || !o->out.empty() || o->steps > 0)
        throw InputError("--probe only listens: drop --resume, --out and --steps");
      Probe(*o);
      return;
    }
    if (!o->resume.empty() && (!o->out.empty() || !o->config.path.empty() || !o->config.overrides.empty())) {
      throw InputError(
          "--resume continues a run with its own config.toml: drop --out, --config and --set (--host, "
          "--port, --local-port and --steps may change)");
    }
    TrainOnRobot(*o);
  });
}

}  // namespace aprl
