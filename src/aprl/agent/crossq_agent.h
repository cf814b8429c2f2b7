// CrossQ (Bhatt et al., ICLR 2024; spec/crossq.md) with APRL's dynamics model: per environment step utd
// critic steps (1 by default) on joint batches, an actor and a temperature step every policy_delay critic
// steps, and one dynamics step; batch renormalisation instead of target networks.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "aprl/agent/crossq_critics.h"
#include "aprl/agent/sac_agent.h"

namespace aprl {

class CrossqAgent : public SacAgent {
 public:
  // The learner of settings.crossq with the shared settings of `settings`.
  CrossqAgent(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed);

  // `batch` holds utd × batch_size transitions; slice k feeds critic step k (a' ~ π(s') with the actor's
  // running statistics, drawn just before it), the last slice also the dynamics step. `penalty` may be null.
  UpdateInfo Update(const TransitionBatch& batch, const ActionPenalty* penalty) override;
  // Fresh actor, critics, dynamics model, normalisation statistics, optimizers and temperature.
  void Reinitialize() override;
  // actor, critics, dynamics, temperature; the critic steps taken and each network's renormalisation steps.
  AgentLayout Layout() override;
  // The policy delay in critic steps, over the critic steps of an update.
  int updates_per_actor_step() const override {
    return std::max(1, settings_.crossq.policy_delay / settings_.crossq.common.utd);
  }
  float CriticUpdate(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                     const CriticTargetInputs& target) override {
    return critics_.Update(observation, action, target);
  }

  CrossqCritics& critics() { return critics_; }
  int64_t critic_steps() const { return critic_steps_; }

 private:
  CrossqCritics critics_;
  int64_t critic_steps_ = 0;  // since the start (the policy delay's phase survives a resume)
  MlpWorkspace next_workspace_;
  TanhGaussianSample next_sample_;
};

}  // namespace aprl
