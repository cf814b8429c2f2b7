// CrossQ (Bhatt et al., ICLR 2024; spec/crossq.md) with APRL's dynamics model: per environment step utd
// critic steps (1 by default) on joint batches, an actor and a temperature step every policy_delay critic
// steps, and one dynamics step; batch renormalisation instead of target networks.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "aprl/agent/actor.h"
#include "aprl/agent/actor_loss.h"
#include "aprl/agent/agent.h"
#include "aprl/agent/crossq_critics.h"
#include "aprl/agent/dynamics_model.h"
#include "aprl/agent/temperature.h"

namespace aprl {

class CrossqAgent : public Agent {
 public:
  // The learner of settings.crossq with the shared settings of `settings`.
  CrossqAgent(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed);

  // `batch` holds utd × batch_size transitions; slice k feeds critic step k (a' ~ π(s') with the actor's
  // running statistics, drawn just before it), the last slice also the dynamics step. `penalty` may be null.
  UpdateInfo Update(const TransitionBatch& batch, const ActionPenalty* penalty) override;
  Eigen::VectorXf SampleAction(const Eigen::VectorXf& observation) override;
  Eigen::VectorXf DeterministicAction(const Eigen::VectorXf& observation) override;
  // Fresh actor, critics, dynamics model, normalisation statistics, optimizers and temperature.
  void Reinitialize() override;
  // actor, critics, dynamics, temperature; the critic steps taken and each network's renormalisation steps.
  AgentLayout Layout() override;

  int samples_per_update() const override { return utd() * batch_size(); }
  int batch_size() const override { return settings_.crossq.common.batch_size; }
  int utd() const override { return settings_.crossq.common.utd; }
  float CriticUpdate(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                     const CriticTargetInputs& target) override {
    return critics_.Update(observation, action, target);
  }
  Actor& actor() override { return actor_; }
  DynamicsModel& dynamics() override { return dynamics_; }
  CrossqCritics& critics() { return critics_; }
  Temperature& temperature() { return temperature_; }
  int64_t critic_steps() const { return critic_steps_; }

 private:
  // The actor and temperature steps on obs (every policy_delay critic steps).
  void UpdateActorAndTemperature(const ConstMatrixRef& obs, const ActionPenalty* penalty, UpdateInfo& info);

  AgentSettings settings_;
  int obs_dim_, action_dim_;
  Rng init_rng_;     // network initialisation (continues across resets)
  Rng actor_rng_;    // policy noise inside updates
  Rng explore_rng_;  // policy noise when acting
  Actor actor_;
  CrossqCritics critics_;
  DynamicsModel dynamics_;
  Temperature temperature_;
  int64_t critic_steps_ = 0;  // since the start (the policy delay's phase survives a resume)
  ActorLoss actor_loss_;
  MlpWorkspace next_workspace_, act_workspace_;
  TanhGaussianSample next_sample_, act_sample_;
  Eigen::MatrixXf noise_;
};

}  // namespace aprl
