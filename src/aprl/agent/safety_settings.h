// Settings of the safety critic of the CMDP baseline (DESIGN.md §4 `safety_critic`, after Ha et al. 2020):
// a critic that predicts falls and the weight with which its prediction penalises the actor.
#pragma once

#include <vector>

namespace aprl {

// The weight the `safety_critic` preset sets. A certain fall (Q_safe = 1) then costs as much as the
// full-speed velocity reward (30 per step) over the safety critic's horizon of 1 / (1 − 0.9) = 10 steps:
// large enough that the actor's Q (a few hundred to a few thousand) does not drown it, small enough that a
// 10 % predicted fall risk (penalty 30) costs no more than one step of walking, so the policy still moves.
inline constexpr double kSafetyCriticPresetWeight = 300.0;

struct SafetySettings {
  double weight = 0.0;                   // actor penalty weight · Q_safe(s, a); 0 = off (no critic trained)
  double discount = 0.9;                 // γ_safe: a fall is credited to the ~10 steps before it
  std::vector<int> hidden = {256, 256};  // layer widths of Q_safe
  double lr = 3e-4;                      // Adam learning rate
  double tau = 0.005;                    // Polyak factor of the target network, per update
  int updates_per_step = 1;              // updates per environment step, on the last slices of the agent's
                                         // batch (1 = the actor's slice; up to the learner's utd)
};

}  // namespace aprl
