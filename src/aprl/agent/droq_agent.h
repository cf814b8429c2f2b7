// The DroQ-style soft actor-critic of the paper with its dynamics model (spec §6): one Update per
// environment step runs utd critic steps, then one actor, one temperature and one dynamics step.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "aprl/agent/action_penalty.h"
#include "aprl/agent/agent_settings.h"
#include "aprl/agent/critic_ensemble.h"
#include "aprl/agent/sac_agent.h"
#include "aprl/agent/transition_batch.h"

namespace aprl {

class DroqAgent : public SacAgent {
 public:
  // The learner of settings.droq with the shared settings of `settings`.
  DroqAgent(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed);

  // `batch` holds utd × batch_size transitions; slice k (columns [k B, (k + 1) B)) feeds critic step k,
  // the last slice also the actor, temperature and dynamics steps. `penalty` may be null.
  UpdateInfo Update(const TransitionBatch& batch, const ActionPenalty* penalty) override;
  // The paper's reset: fresh actor, critics, targets, dynamics model, optimizers and temperature.
  void Reinitialize() override;
  // actor, critics, target_critics, dynamics, temperature.
  AgentLayout Layout() override;
  int updates_per_actor_step() const override { return 1; }
  float CriticUpdate(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                     const CriticTargetInputs& target) override {
    return critics_.Update(observation, action, target);
  }

  // The actor loss on obs with the given policy noise (action_dim × n) and its gradients in the actor's
  // parameters, no step; fills info's actor_loss, penalty and entropy. Public for gradient checks.
  float ActorGradients(const ConstMatrixRef& obs, const Eigen::MatrixXf& noise, const ActionPenalty* penalty,
                       UpdateInfo& info);
  CriticEnsemble& critics() { return critics_; }

 private:
  // Draws a' ~ π(s') for every critic slice and runs the dynamics step; returns the dynamics loss.
  float SampleNextActionsAndUpdateDynamics(const TransitionBatch& batch);
  // The critics as the actor's loss sees them.
  ActionValueGradient Critics();

  CriticEnsemble critics_;
  // Workspaces, allocated on first use.
  std::vector<TanhGaussianSample> next_samples_;  // one per critic slice
  std::vector<MlpWorkspace> slice_workspaces_;    // one per thread
};

}  // namespace aprl
