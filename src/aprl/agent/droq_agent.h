// The DroQ-style soft actor-critic of the paper with its dynamics model (spec §6): one Update per
// environment step runs utd critic steps, then one actor, one temperature and one dynamics step.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aprl/agent/action_penalty.h"
#include "aprl/agent/actor.h"
#include "aprl/agent/actor_loss.h"
#include "aprl/agent/agent.h"
#include "aprl/agent/agent_settings.h"
#include "aprl/agent/critic_ensemble.h"
#include "aprl/agent/dynamics_model.h"
#include "aprl/agent/temperature.h"
#include "aprl/agent/transition_batch.h"

namespace aprl {

class DroqAgent : public Agent {
 public:
  // The learner of settings.droq with the shared settings of `settings`.
  DroqAgent(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed);

  // `batch` holds utd × batch_size transitions; slice k (columns [k B, (k + 1) B)) feeds critic step k,
  // the last slice also the actor, temperature and dynamics steps. `penalty` may be null.
  UpdateInfo Update(const TransitionBatch& batch, const ActionPenalty* penalty) override;
  Eigen::VectorXf SampleAction(const Eigen::VectorXf& observation) override;
  Eigen::VectorXf DeterministicAction(const Eigen::VectorXf& observation) override;
  // The paper's reset: fresh actor, critics, targets, dynamics model, optimizers and temperature.
  void Reinitialize() override;
  // actor, critics, target_critics, dynamics, temperature.
  AgentLayout Layout() override;

  // The actor loss on obs with the given policy noise (action_dim × n) and its gradients in the actor's
  // parameters, no step; fills info's actor_loss, penalty and entropy. Public for gradient checks.
  float ActorGradients(const ConstMatrixRef& obs, const Eigen::MatrixXf& noise, const ActionPenalty* penalty,
                       UpdateInfo& info);

  int samples_per_update() const override { return utd() * batch_size(); }
  int batch_size() const override { return settings_.droq.common.batch_size; }
  int utd() const override { return settings_.droq.common.utd; }
  float CriticUpdate(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                     const CriticTargetInputs& target) override {
    return critics_.Update(observation, action, target);
  }
  const AgentSettings& settings() const { return settings_; }
  Actor& actor() override { return actor_; }
  CriticEnsemble& critics() { return critics_; }
  DynamicsModel& dynamics() override { return dynamics_; }
  Temperature& temperature() { return temperature_; }

 private:
  // Draws a' ~ π(s') for every critic slice and runs the dynamics step; returns the dynamics loss.
  float SampleNextActionsAndUpdateDynamics(const TransitionBatch& batch);
  void UpdateActorAndTemperature(const ConstMatrixRef& obs, const ActionPenalty* penalty, UpdateInfo& info);

  AgentSettings settings_;
  int obs_dim_, action_dim_;
  Rng init_rng_;     // network initialisation (continues across resets)
  Rng actor_rng_;    // policy noise inside updates
  Rng explore_rng_;  // policy noise when acting
  Actor actor_;
  CriticEnsemble critics_;
  DynamicsModel dynamics_;
  Temperature temperature_;
  // Workspaces, allocated on first use.
  std::vector<TanhGaussianSample> next_samples_;  // one per critic slice
  std::vector<MlpWorkspace> slice_workspaces_;    // one per thread
  ActorLoss actor_loss_;
  MlpWorkspace act_workspace_;
  TanhGaussianSample act_sample_;
  Eigen::MatrixXf noise_;
};

}  // namespace aprl
