// The CMDP baseline's safety critic (Ha et al. 2020, paper §VI): Q_safe(s, a) ∈ [0, 1], the discounted
// probability of a fall, learned from the replay buffer's masks, and the actor penalty weight · Q_safe.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "aprl/agent/action_penalty.h"
#include "aprl/agent/actor.h"
#include "aprl/agent/safety_settings.h"
#include "aprl/agent/transition_batch.h"
#include "aprl/core/random.h"
#include "aprl/nn/adam.h"
#include "aprl/nn/mlp.h"
#include "aprl/nn/safetensors.h"
#include "aprl/nn/tanh_gaussian.h"

namespace aprl {

// Q_safe(s, a) = sigmoid(f(s, a)) with f an MLP on concat(s, a) (ReLU blocks, no dropout or LayerNorm),
// trained by binary cross-entropy on the logit towards y = fall + (1 − fall)·γ_safe·Q'_safe(s', a'),
// fall = 1 − mask, with a Polyak-averaged target network. Single-threaded; it is one small network beside
// the agent's ensemble of 20 critic steps per environment step.
class SafetyCritic {
 public:
  SafetyCritic(int obs_dim, int action_dim, const SafetySettings& settings, uint64_t seed);

  // Orthogonal weights (gain √2) from init_rng with the output layer scaled by kOutputScale, so every
  // prediction starts near 0.5 with a near-zero action gradient: a fresh critic must not steer the actor
  // before it has seen falls. Target copied, optimizer reset. The paper's resets call this too.
  void Reinitialize(Rng& init_rng);
  // The same from the critic's own initialisation generator (continues across resets).
  void Reinitialize() { Reinitialize(init_rng_); }

  // a' ~ π(·|s') for the columns of next_observation, the noise from the critic's own generator (so the
  // agent's streams are untouched). The result lives in the critic until the next call.
  const Eigen::MatrixXf& SampleNextActions(const Actor& actor, const ConstMatrixRef& next_observation);

  // One step: BCE loss with its gradients, Adam, Polyak. Returns the loss before the step.
  float Update(const ConstMatrixRef& observation, const ConstMatrixRef& action,
               const Eigen::Ref<const Eigen::RowVectorXf>& mask, const ConstMatrixRef& next_observation,
               const ConstMatrixRef& next_action);
  // The loss mean_b [softplus(f) − y·f] (the BCE of sigmoid(f) against y) with every parameter's
  // gradient, no step; y is fixed (no gradient through the target network).
  float Gradients(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                  const Eigen::Ref<const Eigen::RowVectorXf>& mask, const ConstMatrixRef& next_observation,
                  const ConstMatrixRef& next_action);
  // Adam on the current gradients, then Polyak on the target.
  void ApplyGradients();

  // The trainer's call after DroqAgent::Update on the same batch (utd slices of batch_size columns):
  // settings.updates_per_step updates on the last slices (the last one is the actor's), each with
  // a' ~ π(s') from the actor as it is now. Returns the mean loss.
  float UpdateFromAgentBatch(const TransitionBatch& batch, int batch_size, const Actor& actor);

  // Q_safe(s, a) of the online network for the columns.
  void Predict(const ConstMatrixRef& observation, const ConstMatrixRef& action, Eigen::RowVectorXf& q);
  // q = Q_safe(s, a) and d_action.col(j) = scale · dQ_safe(s_j, a_j)/da_j, no parameter gradients.
  void ValueAndActionGradient(const ConstMatrixRef& observation, const ConstMatrixRef& action, float scale,
                              Eigen::RowVectorXf& q, Eigen::MatrixXf& d_action);

  // Hidden blocks get ReLU's gain √2; the output layer is shrunk by this (see Reinitialize).
  static constexpr float kOutputScale = 0.01f;

  const SafetySettings& settings() const { return settings_; }
  Mlp& network() { return network_; }
  Mlp& target() { return target_; }
  Adam& optimizer() { return adam_; }
  Rng& init_rng() { return init_rng_; }
  Rng& next_action_rng() { return next_action_rng_; }
  // The targets y of the last Gradients call and the mean Q_safe(s, a) there (metrics, tests).
  const Eigen::RowVectorXf& last_targets() const { return y_; }
  float last_q_mean() const { return last_q_mean_; }

 private:
  void StackInputs(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                   Eigen::MatrixXf& input) const;

  int obs_dim_, action_dim_;
  SafetySettings settings_;
  Rng init_rng_;         // network initialisation
  Rng next_action_rng_;  // policy noise of a' ~ π(s')
  Mlp network_;
  Mlp target_;
  Adam adam_;
  // Workspaces, sized on first use and reused: training, penalty evaluation, next-action sampling.
  MlpWorkspace workspace_, target_workspace_, penalty_workspace_, actor_workspace_;
  TanhGaussianSample next_sample_;
  Eigen::MatrixXf input_, target_input_, penalty_input_, d_logit_, d_penalty_;
  Eigen::RowVectorXf y_;
  float last_q_mean_ = 0;
};

// P(s, a) = weight · Q_safe(s, a) for DroqAgent::Update, its action gradient through the critic's online
// network. Evaluate uses the critic's penalty workspace: one caller at a time.
class SafetyPenalty : public ActionPenalty {
 public:
  SafetyPenalty(SafetyCritic* critic, float weight) : critic_(critic), weight_(weight) {}

  void Evaluate(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const override;

  float weight() const { return weight_; }

 private:
  SafetyCritic* critic_;
  float weight_;
};

// Online and target weights as tensors "safety_critic.*" and "target_safety_critic.*" (names disjoint from
// the agent's, so they may share its file) and metadata "safety_hidden". With training_state, also the
// Adam moments ("adam_m/", "adam_v/"), its step count and both generator states ("rng/safety_*").
void AddSafetyCriticTensors(SafetyCritic& critic, bool training_state, TensorMap& tensors,
                            std::map<std::string, std::string>& metadata);
// Reads what AddSafetyCriticTensors wrote (training state only when present); throws InputError naming
// `origin` for other layer sizes, missing tensors or malformed generator states.
void ReadSafetyCriticTensors(SafetyCritic& critic, const TensorMap& tensors,
                             const std::map<std::string, std::string>& metadata, const std::string& origin);
// The whole training state as its own safetensors file (e.g. checkpoints/step_k/safety_critic.safetensors).
void SaveSafetyCriticState(SafetyCritic& critic, const std::filesystem::path& path);
void LoadSafetyCritic(SafetyCritic& critic, const std::filesystem::path& path);

}  // namespace aprl
