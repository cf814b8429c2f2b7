// `aprl env-check`: builds the simulated Go1 and the walking task from a config, checks that the robot stands
// in the nominal pose and reports the task's speed. Exit 0 when it stands, 1 when not, 2 on bad input.
#include <iostream>
#include <memory>
#include <stdexcept>

#include "aprl/app/commands.h"
#include "aprl/app/config_options.h"
#include "aprl/eval/env_check.h"

namespace aprl {
namespace {

struct EnvCheckOptions {
  ConfigOptions config;
  double seconds = 5.0;
  int timing_steps = EnvCheckSettings{}.timing_steps;
  bool json = false;
};

}  // namespace

void AddEnvCheckCommand(CLI::App& app) {
  auto options = std::make_shared<EnvCheckOptions>();
  CLI::App* command = app.add_subcommand(
      "env-check", "Check that the simulated Go1 stands in the nominal pose; report the task's speed");
  AddConfigOptions(command, &options->config);
  command->add_option("--seconds", options->seconds, "how long to hold the nominal pose, s")
      ->check(CLI::Range(0.05, 3600.0));
  command
      ->add_option("--timing-steps", options->timing_steps,
                   "control steps with random actions for the real-time factor")
      ->check(CLI::Range(1, 1000000));
  command->add_flag("--json", options->json, "print one JSON object instead of a summary");
  command->callback([options] {
    Config config = LoadConfig(options->config);
    config.sim.scene = ResolveDataPath(config.sim.scene).string();
    EnvCheckSettings settings;
    settings.hold_seconds = options->seconds;
    settings.timing_steps = options->timing_steps;
    const EnvCheckReport report =
        RunEnvCheck(config.sim, config.robot, config.task, config.reward, config.run.seed, settings);
    std::cout << (options->json ? ToJson(report).dump(2) + "\n" : Summary(report));
    const std::string problem = StandingProblem(report, settings);
    if (!problem.empty()) throw std::runtime_error("the robot does not stand: " + problem);
  });
}

}  // namespace aprl
