#include "aprl/app/policy_selection.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "aprl/app/trained_agent.h"
#include "aprl/core/error.h"
#include "aprl/eval/policy_eval.h"
#include "aprl/train/checkpoint_store.h"

namespace aprl {
namespace {

struct PolicyCandidate {
  int64_t step = 0;
  double forward_velocity_mps = 0;  // mean over the validation episodes
};

// Of equally fast candidates (in step order) the latest.
size_t FastestCandidate(const std::vector<PolicyCandidate>& candidates) {
  size_t best = 0;
  for (size_t k = 1; k < candidates.size(); ++k) {
    if (candidates[k].forward_velocity_mps >= candidates[best].forward_velocity_mps) best = k;
  }
  return best;
}

}  // namespace

void CheckValidationEpisodes(const EvalSettings& e) {
  if (!e.select_policy || e.validation_seed >= e.seed + e.episodes ||
      e.seed >= e.validation_seed + e.episodes)
    return;
  throw InputError("eval.validation_seed = " + std::to_string(e.validation_seed) +
                   ": its episodes overlap the evaluation's (eval.seed = " + std::to_string(e.seed) +
                   ", eval.episodes = " + std::to_string(e.episodes) +
                   "); a policy must not be chosen on the episodes it is judged on: use at most " +
                   std::to_string(e.seed - e.episodes) + " (default 500)");
}

RunEnding SelectPolicy(const Config& eval_config, const std::filesystem::path& run, Agent& last,
                       int64_t last_step) {
  Config validation = eval_config;
  validation.eval.seed = eval_config.eval.validation_seed;
  std::vector<PolicyCandidate> candidates;
  std::vector<std::unique_ptr<Agent>> agents;  // null for the last step's
  const auto add = [&](int64_t step, std::unique_ptr<Agent> agent) {
    const PolicyEval eval = EvaluatePolicy(validation, agent ? *agent : last, "validation");
    candidates.push_back({step, eval.forward_velocity().mean});
    agents.push_back(std::move(agent));
  };
  for (const std::filesystem::path& checkpoint : CheckpointStore(run).List()) {
    const int64_t step = CheckpointStore::StepOf(checkpoint);
    if (step < last_step) add(step, LoadCheckpointAgent(run, eval_config, step));
  }
  add(last_step, nullptr);

  const size_t best = FastestCandidate(candidates);
  nlohmann::json listed = nlohmann::json::array();
  for (const PolicyCandidate& c : candidates)
    listed.push_back({{"step", c.step}, {"forward_velocity_mps", c.forward_velocity_mps}});
  RunEnding ending{.policy = std::move(agents[best]), .policy_step = candidates[best].step};
  ending.summary["selection"] = {{"validation_seed", validation.eval.seed},
                                 {"episodes", validation.eval.episodes},
                                 {"candidates", listed},
                                 {"policy_step", ending.policy_step}};
  return ending;
}

}  // namespace aprl
