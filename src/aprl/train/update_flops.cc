#include "aprl/train/update_flops.h"

#include <vector>

namespace aprl {
namespace {

// Σ over layers of inputs × outputs: multiply-adds per column of one forward pass, and of the input
// gradient (which skips the first layer except for `first_rows` of its inputs).
struct LayerMacs {
  double forward = 0, input_gradient = 0;
};

LayerMacs Macs(int inputs, const std::vector<int>& hidden, int outputs, int first_rows) {
  LayerMacs m;
  int width = inputs;
  std::vector<int> widths = hidden;
  widths.push_back(outputs);
  for (size_t i = 0; i < widths.size(); ++i) {
    m.forward += static_cast<double>(width) * widths[i];
    m.input_gradient += static_cast<double>(i == 0 ? first_rows : width) * widths[i];
    width = widths[i];
  }
  return m;
}

bool CrossQ(const AgentSettings& a) { return a.algorithm == "crossq"; }

// A network with batch renormalisation on its input takes every input row's gradient (its parameters).
int FirstRows(const AgentSettings& a, int inputs, int wanted) { return CrossQ(a) ? inputs : wanted; }

}  // namespace

double CriticUpdateFlops(int obs_dim, int action_dim, const AgentSettings& a) {
  const LearnerSettings& l = a.learner();
  const int inputs = obs_dim + action_dim;
  const LayerMacs critic = Macs(inputs, l.critic_hidden, 1, FirstRows(a, inputs, 0));
  // DroQ: target forward, critic forward, weight gradients, input gradients. CrossQ: no target, but every
  // pass over the joint batch of twice the columns.
  const double per_column = CrossQ(a) ? 2 * (2 * critic.forward + critic.input_gradient)
                                      : 3 * critic.forward + critic.input_gradient;
  return 2.0 * l.batch_size * a.num_critics * per_column;
}

double EnvStepFlops(int obs_dim, int action_dim, const AgentSettings& a) {
  const LearnerSettings& l = a.learner();
  const int inputs = obs_dim + action_dim;
  const LayerMacs actor = Macs(obs_dim, l.actor_hidden, 2 * action_dim, FirstRows(a, obs_dim, 0));
  const LayerMacs critic = Macs(inputs, l.critic_hidden, 1, FirstRows(a, inputs, action_dim));
  const LayerMacs dynamics = Macs(inputs, a.dynamics_hidden, obs_dim, 0);
  const double b = l.batch_size;
  const double next_actions = l.utd * b * actor.forward;
  // Actor step: actor forward and backward, critics forward and input gradient (no weight gradients).
  const double actor_step = b * (2 * actor.forward + actor.input_gradient) +
                            b * a.num_critics * (critic.forward + critic.input_gradient);
  const double actor_steps = CrossQ(a) ? static_cast<double>(l.utd) / a.crossq.policy_delay : 1.0;
  const double dynamics_step = b * (2 * dynamics.forward + dynamics.input_gradient);
  return l.utd * CriticUpdateFlops(obs_dim, action_dim, a) +
         2.0 * (next_actions + actor_steps * actor_step + dynamics_step);
}

}  // namespace aprl
