// `aprl eval`: the evaluation protocol (DESIGN.md §5) for a run's deterministic policy in a scenario; the
// result goes to stdout (table or JSON) and, unless --set changed the run's config or --checkpoint chose an
// earlier policy, to <run>/eval/<scenario>.json.
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "aprl/app/commands.h"
#include "aprl/app/trained_agent.h"
#include "aprl/eval/policy_eval.h"
#include "aprl/train/run_folder.h"
#include "aprl/train/scenario.h"

namespace aprl {
namespace {

struct EvalOptions {
  std::string run;
  std::string scenario = "flat";
  int episodes = 0;
  double seconds = 0;
  bool json = false;
  int64_t checkpoint = -1;  // -1: the run's final policy (or its newest checkpoint's)
  std::vector<std::string> overrides;
};

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand("eval", "Evaluate a run's deterministic policy in a scenario");
  command->add_option("--run", o->run, "run folder")->required();
  command->add_option("--scenario", o->scenario, "flat (default), ramp, mattress, grass, frozen_joint");
  command->add_option("--episodes", o->episodes, "episodes (default eval.episodes = 3)")
      ->check(CLI::Range(1, 1000));
  command->add_option("--seconds", o->seconds, "velocity window, s (default eval.seconds = 20)")
      ->check(CLI::Range(0.05, 3600.0));
  command->add_flag("--json", o->json, "print one JSON object");
  command
      ->add_option(
          "--checkpoint", o->checkpoint,
          "evaluate the policy of the run's checkpoint at this step (checkpoints/step_<k>) instead of "
          "its final one (the result is printed, not written into the run)")
      ->check(CLI::Range(0, 2147483647));
  command
      ->add_option("--set", o->overrides,
                   "evaluate with one key of the run's config changed, e.g. --set task.path_lookahead=2 "
                   "(the result is printed, not written into the run)")
      ->take_all();
  command->callback([o] {
    Config config = RunConfigInScenario(o->run, o->scenario, o->overrides);
    if (o->episodes > 0) config.eval.episodes = o->episodes;
    if (o->seconds > 0) config.eval.set_window(o->seconds);
    const bool final_policy = o->checkpoint < 0;
    const std::unique_ptr<Agent> agent =
        final_policy ? LoadTrainedAgent(o->run, config) : LoadCheckpointAgent(o->run, config, o->checkpoint);
    const PolicyEval eval = EvaluatePolicy(config, *agent, o->scenario);
    // The run's own evaluation file is of its own config and final policy; another must not overwrite it.
    if (o->overrides.empty() && final_policy) WriteEvalResult(o->run, o->scenario, ToJson(eval));
    std::cout << (o->json ? ToJson(eval).dump(2) + "\n" : Table(eval));
  });
}

}  // namespace aprl
