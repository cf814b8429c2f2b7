// What both learners share as soft actor-critics with APRL's dynamics model: the actor, the temperature,
// the dynamics model, the generators of initialisation and policy noise, acting, the actor's step and the
// layout of these parts in files. DroqAgent and CrossqAgent add their critics and their Update.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "aprl/agent/actor.h"
#include "aprl/agent/actor_loss.h"
#include "aprl/agent/agent.h"
#include "aprl/agent/dynamics_model.h"
#include "aprl/agent/temperature.h"

namespace aprl {

class SacAgent : public Agent {
 public:
  float FitActorToPenalty(const ConstMatrixRef& observation, const ActionPenalty& penalty) override;
  Eigen::VectorXf SampleAction(const Eigen::VectorXf& observation) override;
  Eigen::VectorXf DeterministicAction(const Eigen::VectorXf& observation) override;
  int samples_per_update() const override { return utd() * batch_size(); }
  int batch_size() const override { return learner_.batch_size; }
  int utd() const override { return learner_.utd; }
  Actor& actor() override { return actor_; }
  DynamicsModel& dynamics() override { return dynamics_; }
  Temperature& temperature() { return temperature_; }
  const AgentSettings& settings() const { return settings_; }

 protected:
  // `learner` is the learner's own section of `settings` and `actor` its actor.
  SacAgent(int obs_dim, int action_dim, const AgentSettings& settings, const LearnerSettings& learner,
           const ActorSpec& actor, uint64_t seed);

  // One actor step (its loss with the critics seen through `critics` and the actor sampled in `mode`, on
  // obs with fresh policy noise), then one temperature step; fills info's actor and temperature fields.
  void UpdateActorAndTemperature(NormMode mode, const ConstMatrixRef& obs, const ActionValueGradient& critics,
                                 const ActionPenalty* penalty, UpdateInfo& info);
  // The layout of `algorithm` with the learner's critic networks and optimizers between the actor and the
  // dynamics model, the shared generators and the shapes every file must match.
  AgentLayout SharedLayout(const std::string& algorithm, std::vector<AgentLayout::Network> critics,
                           const std::vector<Adam*>& critic_optimizers);

  AgentSettings settings_;
  LearnerSettings learner_;
  int obs_dim_, action_dim_;
  Rng init_rng_;     // network initialisation (continues across resets)
  Rng actor_rng_;    // policy noise inside updates
  Rng explore_rng_;  // policy noise when acting
  Actor actor_;
  DynamicsModel dynamics_;
  Temperature temperature_;
  ActorLoss actor_loss_;

 private:
  // Fresh policy noise for the columns of obs in noise_.
  void DrawPolicyNoise(const ConstMatrixRef& obs);

  MlpWorkspace act_workspace_;
  TanhGaussianSample act_sample_;
  Eigen::MatrixXf noise_;
};

}  // namespace aprl
