// Settings of the two learners (DroQ-style SAC, the paper's; CrossQ, spec/crossq.md), their dynamics model
// and replay buffer (spec §6.1-§6.5). What differs by learner lives in its own section: [droq], [crossq].
#pragma once

#include <string>
#include <vector>

#include "aprl/nn/matmul_kernel.h"

namespace aprl {

// What both learners have, each with its own values, so that switching agent.algorithm switches them all.
struct LearnerSettings {
  int utd = 20;                                 // critic updates per environment step (update-to-data ratio)
  int batch_size = 256;                         // transitions per gradient step
  std::vector<int> actor_hidden = {256, 256};   // actor layer widths
  std::vector<int> critic_hidden = {256, 256};  // each critic's layer widths
  double actor_lr = 3e-4;                       // Adam learning rates
  double critic_lr = 3e-4;
  double temperature_lr = 3e-4;
  double adam_beta1 = 0.9;  // Adam's β1 for the actor, the critics and the temperature
};

// The paper's learner: 2 critics with dropout and LayerNorm, target critics, utd 20.
struct DroqSettings {
  LearnerSettings common;
  double tau = 0.005;               // Polyak factor of the target critics, per critic step
  double critic_dropout = 0.01;     // dropout rate in the critics (DroQ)
  bool critic_layer_norm = true;    // LayerNorm after dropout in the critics
  double critic_grad_clip = 100.0;  // global-norm clip of the critic gradient; 0 = none
};

// CrossQ: batch renormalisation, no target critics, the joint pass over (s, a) and (s', a'), utd 1.
struct CrossqSettings {
  LearnerSettings common = {.utd = 1,
                            .batch_size = 256,
                            .actor_hidden = {256, 256},
                            .critic_hidden = {256, 256},
                            .actor_lr = 1e-3,
                            .critic_lr = 1e-3,
                            .temperature_lr = 1e-3,
                            .adam_beta1 = 0.5};
  int policy_delay = 3;            // critic steps per actor and temperature step
  bool actor_batch_renorm = true;  // batch renormalisation in the actor too (CrossQ's "brn_actor")
  int renorm_warmup = 5000;        // statistics updates of plain batch normalisation before renormalising
  double renorm_momentum = 0.99;   // of the running statistics
};

struct AgentSettings {
  std::string algorithm = "droq";                 // the learner: droq (the paper's) or crossq
  int num_critics = 2;                            // critics in the ensemble (min over all for the target)
  std::vector<int> dynamics_hidden = {256, 256};  // dynamics model layer widths
  double dynamics_lr = 3e-4;                      // the dynamics model's Adam learning rate
  double discount = 0.99;                         // γ
  double init_temperature = 0.1;                  // α at the start and after a reset
  double target_entropy = -12.0;                  // entropy the temperature steers towards
  int replay_capacity = 200000;                   // transitions kept; the oldest are overwritten beyond this
  int threads = 2;  // worker threads (the critics of the ensemble run in parallel)
  std::string matmul = kDefaultMatmulKernel;  // the layers' products: eigen, onednn, onednn_bf16 (critics)
  DroqSettings droq;
  CrossqSettings crossq;

  // The settings of the learner that `algorithm` names.
  const LearnerSettings& learner() const { return algorithm == "crossq" ? crossq.common : droq.common; }
  LearnerSettings& learner() { return algorithm == "crossq" ? crossq.common : droq.common; }
  // The product kernel of the critics, and that of the other networks (the same library in FP32).
  MatmulKernel critic_matmul() const { return ParseMatmulKernel(matmul, "agent.matmul"); }
  MatmulKernel network_matmul() const { return Fp32Of(critic_matmul()); }
};

// The learners agent.algorithm may name.
inline const std::vector<std::string> kAlgorithms = {"droq", "crossq"};

}  // namespace aprl
