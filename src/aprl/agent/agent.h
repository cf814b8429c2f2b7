// The learner interface that every trainer, the evaluation, the benchmark and the real-time loop use, so
// none of them names a learner: DroqAgent (the paper's) and CrossqAgent implement it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "aprl/agent/action_penalty.h"
#include "aprl/agent/actor.h"
#include "aprl/agent/agent_settings.h"
#include "aprl/agent/critic_target.h"
#include "aprl/agent/dynamics_model.h"
#include "aprl/agent/transition_batch.h"
#include "aprl/core/random.h"
#include "aprl/nn/adam.h"

namespace aprl {

// Losses and statistics of one Update, for the metrics.
struct UpdateInfo {
  float critic_loss = 0;           // mean over the update's critic steps
  float q_mean = 0;                // mean Q(s, a) of the last critic step
  float critic_gradient_norm = 0;  // global norm before clipping, last critic step
  int actor_steps = 0;             // actor and temperature steps in this update (CrossQ: often none)
  float actor_loss = 0;            // mean of α log π − mean_k Q_k + P (of the update's last actor step)
  float penalty = 0;               // mean P of the actor's samples
  float entropy = 0;               // −mean log π of the actor's samples
  float temperature = 0;           // α after the step
  float temperature_loss = 0;
  float dynamics_loss = 0;  // before the step
};

// Everything of an agent that files hold, by the names a PyTorch user maps.
struct AgentLayout {
  // A network as final/<file>.safetensors holds it: its parameters and its normalisation statistics.
  struct Network {
    std::string file;
    ParameterList tensors;
  };
  // A count that is state but no tensor (an optimizer's steps are Adam's own).
  struct Counter {
    std::string name;
    std::function<int64_t()> get;
    std::function<void(int64_t)> set;
  };
  std::vector<Network> networks;  // the actor first
  std::vector<Adam*> optimizers;
  std::vector<std::pair<std::string, Rng*>> generators;
  std::vector<Counter> counters;
  std::map<std::string, std::string> shapes;  // what a file must match to load: learner, layer sizes
};

class Agent {
 public:
  virtual ~Agent() = default;

  // One update from samples_per_update() transitions: the learner's critic steps, its actor and
  // temperature steps with the actor penalised by `penalty` (may be null), and one dynamics step.
  virtual UpdateInfo Update(const TransitionBatch& batch, const ActionPenalty* penalty) = 0;
  // Transitions one Update takes from the replay buffer.
  virtual int samples_per_update() const = 0;
  // Transitions per gradient step (the size of each slice of an Update's batch).
  virtual int batch_size() const = 0;
  // Critic steps per environment step (the update-to-data ratio of the network-reset interval).
  virtual int utd() const = 0;
  // Updates (environment steps) per actor step: 1 when every update steps the actor; the span over which
  // a benchmark averages an update's cost.
  virtual int updates_per_actor_step() const = 0;
  // One critic step on batch_size() transitions with a' already drawn: the unit in which the learners'
  // costs are compared (`aprl bench`). Returns the critic loss.
  virtual float CriticUpdate(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                             const CriticTargetInputs& target) = 0;
  // One actor step on α log π + P alone (the critics not consulted, α kept), on obs with fresh policy noise:
  // fits a fresh policy inside the soft limit before it acts (limits.fit_steps). Returns the mean P before it.
  virtual float FitActorToPenalty(const ConstMatrixRef& observation, const ActionPenalty& penalty) = 0;
  // A sampled action for one observation (exploration), from the agent's own generator.
  virtual Eigen::VectorXf SampleAction(const Eigen::VectorXf& observation) = 0;
  // tanh(μ(s)) for one observation (evaluation, with the running normalisation statistics).
  virtual Eigen::VectorXf DeterministicAction(const Eigen::VectorXf& observation) = 0;
  // The paper's reset: fresh actor, critics, dynamics model, optimizers and temperature.
  virtual void Reinitialize() = 0;
  // The policy (the real-time trainer's snapshot, the fall critic's a').
  virtual Actor& actor() = 0;
  // The model whose prediction error is APRL's surprise.
  virtual DynamicsModel& dynamics() = 0;
  // Its networks, optimizers, generators and counters, for checkpoints and exports.
  virtual AgentLayout Layout() = 0;
};

// "256,256": layer widths as file metadata.
std::string Widths(const std::vector<int>& widths);

// The actor of each learner, and of the one agent.algorithm names (the real-time control thread's copy).
ActorSpec DroqActorSpec(const AgentSettings& settings);
ActorSpec CrossqActorSpec(const AgentSettings& settings);
ActorSpec ActorSpecFor(const AgentSettings& settings);

// The learner agent.algorithm names, freshly initialised from `seed`.
std::unique_ptr<Agent> MakeAgent(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed);

}  // namespace aprl
