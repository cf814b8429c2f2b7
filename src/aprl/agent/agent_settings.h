// Settings of the DroQ-style soft actor-critic, its dynamics model and replay buffer (spec §6.1-§6.5).
#pragma once

#include <vector>

namespace aprl {

struct AgentSettings {
  int utd = 20;                             // critic updates per environment step (update-to-data ratio)
  int batch_size = 256;                     // transitions per gradient step
  std::vector<int> actor_hidden = {256, 256};     // actor layer widths
  int num_critics = 2;                      // critics in the ensemble (min over all for the target)
  std::vector<int> critic_hidden = {256, 256};    // each critic's layer widths
  std::vector<int> dynamics_hidden = {256, 256};  // dynamics model layer widths
  double actor_lr = 3e-4;                   // Adam learning rates
  double critic_lr = 3e-4;
  double temperature_lr = 3e-4;
  double dynamics_lr = 3e-4;
  double discount = 0.99;                   // γ
  double tau = 0.005;                       // Polyak factor of the target critics, per critic step
  double init_temperature = 0.1;            // α at the start and after a reset
  double target_entropy = -12.0;            // entropy the temperature steers towards
  double critic_dropout = 0.01;             // dropout rate in the critics (DroQ)
  bool critic_layer_norm = true;            // LayerNorm after dropout in the critics
  double critic_grad_clip = 100.0;          // global-norm clip of the critic gradient; 0 = none
  int replay_capacity = 200000;             // transitions kept; the oldest are overwritten beyond this
  int threads = 2;                          // worker threads (the critics of the ensemble run in parallel)
};

}  // namespace aprl
