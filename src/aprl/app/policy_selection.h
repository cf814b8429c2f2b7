// The end-of-training choice of the policy a run delivers (eval.select_policy): the last step's policy and
// every kept checkpoint's, each evaluated on validation episodes (eval.validation_seed + k, never the
// evaluation's), and the fastest delivered. A policy caught at its last step in a passing collapse, or one
// that walks only once it is walking, stands still from the fixed start; an earlier one often does not.
#pragma once

#include <cstdint>
#include <filesystem>

#include "aprl/agent/agent.h"
#include "aprl/train/config.h"
#include "aprl/train/trainer.h"

namespace aprl {

// InputError when eval.select_policy would choose on episodes that eval.seed's evaluation also uses.
void CheckValidationEpisodes(const EvalSettings& eval);

// The run's `last` agent (at `last_step`) against its kept checkpoints of earlier steps, in the robot, task
// and protocol of `eval_config` from its eval.validation_seed. The ending's policy is null when the last
// wins; its summary holds {"selection": {validation_seed, episodes, candidates: [{step, velocity}],
// policy_step}}; of equally fast candidates the latest.
RunEnding SelectPolicy(const Config& eval_config, const std::filesystem::path& run, Agent& last,
                       int64_t last_step);

}  // namespace aprl
