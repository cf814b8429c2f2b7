// The DroQ-style soft actor-critic of the paper with its dynamics model (spec §6): one Update per
// environment step runs utd critic steps, then one actor, one temperature and one dynamics step.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aprl/agent/action_penalty.h"
#include "aprl/agent/actor.h"
#include "aprl/agent/agent_settings.h"
#include "aprl/agent/critic_ensemble.h"
#include "aprl/agent/dynamics_model.h"
#include "aprl/agent/temperature.h"
#include "aprl/agent/transition_batch.h"

namespace aprl {

// Losses and statistics of one Update, for the metrics.
struct UpdateInfo {
  float critic_loss = 0;      // mean over the utd critic steps
  float q_mean = 0;           // mean Q(s, a) of the last critic step
  float critic_gradient_norm = 0;  // global norm before clipping, last critic step
  float actor_loss = 0;       // mean of α log π − mean_k Q_k + P
  float penalty = 0;          // mean P of the actor's samples
  float entropy = 0;          // −mean log π of the actor's samples
  float temperature = 0;      // α after the step
  float temperature_loss = 0;
  float dynamics_loss = 0;    // before the step
};

class DroqAgent {
 public:
  DroqAgent(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed);

  // `batch` holds utd × batch_size transitions; slice k (columns [k B, (k + 1) B)) feeds critic step k,
  // the last slice also the actor, temperature and dynamics steps. `penalty` may be null.
  UpdateInfo Update(const TransitionBatch& batch, const ActionPenalty* penalty);
  // A sampled action for one observation (exploration), from the agent's own generator.
  Eigen::VectorXf SampleAction(const Eigen::VectorXf& observation);
  // tanh(μ(s)) for one observation (evaluation).
  Eigen::VectorXf DeterministicAction(const Eigen::VectorXf& observation);
  // The paper's reset: fresh actor, critics, targets, dynamics model, optimizers and temperature.
  void Reinitialize();

  // The actor loss on obs with the given policy noise (action_dim × n) and its gradients in the actor's
  // parameters, no step; fills info's actor_loss, penalty and entropy. Public for gradient checks.
  float ActorGradients(const ConstMatrixRef& obs, const Eigen::MatrixXf& noise, const ActionPenalty* penalty,
                       UpdateInfo& info);

  int samples_per_update() const { return settings_.utd * settings_.batch_size; }
  const AgentSettings& settings() const { return settings_; }
  Actor& actor() { return actor_; }
  CriticEnsemble& critics() { return critics_; }
  DynamicsModel& dynamics() { return dynamics_; }
  Temperature& temperature() { return temperature_; }
  // Every generator the agent owns, by name (for checkpoints).
  std::vector<std::pair<std::string, Rng*>> generators();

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
  MlpWorkspace actor_workspace_, act_workspace_;
  TanhGaussianSample actor_sample_, act_sample_;
  Eigen::RowVectorXf q_, penalty_, d_log_prob_;
  Eigen::MatrixXf d_action_, penalty_gradient_, noise_, observation_;
};

}  // namespace aprl
