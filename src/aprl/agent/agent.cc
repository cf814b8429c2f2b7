#include "aprl/agent/agent.h"

#include <stdexcept>

#include "aprl/agent/crossq_agent.h"
#include "aprl/agent/droq_agent.h"

namespace aprl {

std::string Widths(const std::vector<int>& widths) {
  std::string s;
  for (int w : widths) {
    if (!s.empty()) s += ',';
    s += std::to_string(w);
  }
  return s;
}

ActorSpec DroqActorSpec(const AgentSettings& settings) {
  const DroqSettings& s = settings.droq;
  return ActorSpec{.hidden = s.common.actor_hidden,
                   .learning_rate = static_cast<float>(s.common.actor_lr),
                   .adam_beta1 = static_cast<float>(s.common.adam_beta1),
                   .matmul = settings.network_matmul()};
}

ActorSpec CrossqActorSpec(const AgentSettings& settings) {
  const CrossqSettings& s = settings.crossq;
  return ActorSpec{.hidden = s.common.actor_hidden,
                   .learning_rate = static_cast<float>(s.common.actor_lr),
                   .adam_beta1 = static_cast<float>(s.common.adam_beta1),
                   .batch_renorm = s.actor_batch_renorm,
                   .renorm = RenormSettings(s),
                   .matmul = settings.network_matmul()};
}

ActorSpec ActorSpecFor(const AgentSettings& settings) {
  return settings.algorithm == "crossq" ? CrossqActorSpec(settings) : DroqActorSpec(settings);
}

std::unique_ptr<Agent> MakeAgent(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed) {
  if (settings.algorithm == "droq") return std::make_unique<DroqAgent>(obs_dim, action_dim, settings, seed);
  if (settings.algorithm == "crossq")
    return std::make_unique<CrossqAgent>(obs_dim, action_dim, settings, seed);
  // The config schema admits only these; a caller that built settings by hand gets told.
  throw std::invalid_argument("agent.algorithm '" + settings.algorithm + "' is not a learner (droq, crossq)");
}

}  // namespace aprl
