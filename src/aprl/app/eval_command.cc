// `aprl eval`: the deterministic policy of a run on the simulated Go1 (final networks, else the newest
// checkpoint), with its mean forward velocity and falls.
#include <iostream>
#include <memory>

#include "aprl/agent/agent_state.h"
#include "aprl/app/commands.h"
#include "aprl/core/error.h"
#include "aprl/eval/policy_eval.h"
#include "aprl/robot/go1_constants.h"
#include "aprl/task/observation.h"
#include "aprl/train/checkpoint_store.h"
#include "aprl/train/run_folder.h"

namespace aprl {
namespace {

struct EvalOptions {
  std::string run;
  double seconds = 20.0;
  bool json = false;
};

// The run's trained agent: final/ when the run is complete, else its newest valid checkpoint.
void LoadTrainedAgent(const std::filesystem::path& run, DroqAgent& agent) {
  if (std::filesystem::exists(run / kFinalFolder / "actor.safetensors")) {
    LoadAgentNetworks(agent, run / kFinalFolder);
    return;
  }
  const auto latest = CheckpointStore(run).LatestValid([](const std::string& w) { std::cerr << w << "\n"; });
  if (!latest) throw InputError(run.string() + " has neither final/ networks nor a valid checkpoint to evaluate");
  LoadAgent(agent, *latest / "agent.safetensors");
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand("eval", "Evaluate a run's deterministic policy on the simulated Go1");
  command->add_option("--run", o->run, "run folder")->required();
  command->add_option("--seconds", o->seconds, "simulated seconds (default 20)")->check(CLI::Range(0.05, 3600.0));
  command->add_flag("--json", o->json, "print one JSON object");
  command->callback([o] {
    const Config config = LoadRunConfig(o->run);
    DroqAgent agent(kObservationDim, kActionDim, config.agent, static_cast<uint64_t>(config.run.seed));
    LoadTrainedAgent(o->run, agent);
    const PolicyEvalResult result = EvaluatePolicy(config, agent, o->seconds);
    if (o->json) {
      std::cout << ToJson(result).dump(2) << "\n";
    } else {
      std::cout << Summary(result) << "\n";
    }
  });
}

}  // namespace aprl
