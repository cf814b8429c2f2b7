// Settings of the action limits: APRL's soft limit A(t) (growth, shrink on surprise, network resets) and the
// other ways of bounding the policy that the method presets compare (DESIGN.md §4).
#pragma once

#include <array>
#include <string>

namespace aprl {

struct LimitsSettings {
  // How A acts: "soft" = penalty on the actor only, actions executed over [−1, 1] (APRL); "hard" = actions
  // clipped at ±A before execution (hard_constraint); "box" = actions clipped to the nominal pose ±
  // restricted_range in joint space (restricted); "none" = full range, no penalty (no_reg and the baselines).
  std::string mode = "soft";
  double start = 0.35;       // A_start (the released code's value; the paper gives none)
  double end = 0.6;          // A_end
  int growth_steps = 30000;  // N: environment steps from A_start to A_end
  bool adaptive = true;      // shrink on surprise (false: non_adaptive, constant growth only)
  // The surprise signal: "newest" = squared error of the newest transition (Algorithm 1); "ema_at_falls" =
  // the released code's EMA (factor 0.5) of the error over the latest 256 transitions, checked at falls.
  std::string error_signal = "newest";
  // Per-dimension scale of the squared error: "none", or "observation_std" = each dimension divided by the
  // running standard deviation of that observation dimension (torques and angles then weigh alike). The
  // default, because the raw error is dominated by torques and joint velocities: measured here, a trained
  // model's raw error has median 0.5–0.9 and p95 1.2–2.7 (any Δ_M is then crossed by routine steps), its
  // normalised error median 0.2–0.3 and p95 0.55–0.8 while walking, so Δ_M = 1.5 marks real surprises.
  std::string error_normalization = "observation_std";
  double shrink_threshold = 1.5;    // Δ_M
  double shrink_factor = 0.9;       // on surprise growth restarts from factor · A (Algorithm 1 line 11)
  bool restart_from_start = false;  // the released code restarts from A_start instead
  // Lowest value a shrink restarts growth from: A_i ← max(min_restart, shrink_factor·A). 0 = Algorithm 1 as
  // written, where surprises on consecutive steps shrink A geometrically towards 0 (an untrained model is
  // surprised at almost every step); min_restart = start keeps A at or above A_start, like the released code.
  double min_restart = 0.0;
  // Steps of growth (Algorithm 1's i) after a shrink or a reset before a surprise may shrink A again, for the
  // "newest" signal. 0 = Algorithm 1 as written, where every surprising step shrinks: a burst of surprising
  // steps (measured here: 53 shrinks in 1 000 steps with 2 falls) compounds 0.9 per step and drives A to ~0.
  // With a cooldown a burst shrinks once: 65–90 % of Algorithm 1's shrinks came within 200 steps of the
  // previous one, the echo of that shrink rather than new dynamics (docs/results/README.md).
  int shrink_cooldown = 500;
  // R: steps over which A climbs back to the growth schedule after a shrink. 0 = Algorithm 1, where a shrink
  // restarts a fresh N-step ramp from the shrunk value: measured here, shrinks every ~6 000 steps then hold A
  // near 0.4 (each ramp regains 0.05 before the next shrink takes 0.04), never near A_end. With R > 0 the
  // schedule (A_start → A_end over N steps since the run began) goes on, a shrink opens a dip below it
  // (to shrink_factor·A), and the dip closes linearly over R steps; a shrink within a dip deepens it.
  // Screened on seeds 5–7 (docs/results/README.md): R = 5 000 against 0, eval velocity 0.777 against 0.742
  // m/s, 0.3 m/s reached at step 11 000 against 16 000, falls 70 against 64.
  int recovery_steps = 5000;
  // Growth tied to competence (issue 16's candidate; with recovery_steps > 0 and adaptive): while the robot
  // has not fallen for calm_steps environment steps, the schedule S(j) advances calm_growth steps per step
  // instead of one, so the limit grows faster while the policy keeps the robot up. 1 = the fixed schedule
  // of Algorithm 1 and the released code. non_adaptive (adaptive false) keeps the fixed schedule. Screened
  // on seeds 5–7 (docs/results/README.md): g = 3 and 6 fell 59 and 65 times against 48 and reached 0.3 m/s
  // no sooner (10 333 and 9 667 steps against 9 333), so it stays off.
  double calm_growth = 1.0;
  int calm_steps = 500;
  // Whether a fall's own transition may shrink A ("newest" signal). A fall is always surprising, so with false
  // only the surprises the robot survives shrink the limit. Issue 16's candidate; true = Algorithm 1.
  bool shrink_at_falls = true;
  // A threshold set against the surprise's own running distribution ("newest" signal): with threshold_z > 0,
  // a step shrinks A when its surprise reaches max(Δ_M, exp(μ + z·σ)), μ and σ the running mean and standard
  // deviation of the log-surprise over the counted steps (exponential moving, half-life threshold_halflife
  // steps), once threshold_halflife steps have counted (Δ_M alone before). 0 = the fixed Δ_M of the paper.
  double threshold_z = 0.0;
  int threshold_halflife = 2000;
  // A shift of the surprise's level rather than one surprising step ("newest" signal): with level_shift > 1,
  // A shrinks when the recent geometric mean of the surprise (exponential moving, half-life level_halflife
  // steps) reaches level_shift × its long-run one (half-life threshold_halflife, once that many steps have
  // counted); the long-run level then takes the recent one, so that one shift shrinks once. Measured
  // (issue 16): a frozen thigh doubles the surprise's median while its p99 stays far below Δ_M. 0 = off
  // (Algorithm 1). 1.5 is the default since a replication on fresh seeds 16–23 (docs/results/README.md): it
  // shrank at 8 of 8 frozen-joint onsets (Δ_M alone: 0 of 8) and fell and walked no worse on flat ground.
  double level_shift = 1.5;
  int level_halflife = 100;
  // Environment steps of training (after train.start_training) before a surprise may shrink the limit: the
  // dynamics model's error only measures familiarity once it has learned the robot (measured here: the
  // error falls from ~25 to ~0.5 in its first ~1000 updates). The released code's ema_at_falls ignores it.
  int surprise_start = 1000;
  // Actor steps on the soft limit's penalty alone (with the entropy term, the critics not consulted) just
  // before a fresh policy first acts: at train.start_training and after each network reset. A fresh
  // tanh-Gaussian policy spreads its samples over the whole range, far outside A; measured here (CrossQ, 5
  // runs), a third of the action dimensions lay outside A over the first 1 000 steps of learning, and 25–45 %
  // of a run's falls came in those steps. 1 000 steps bring the penalty of the fresh actor's samples near 0
  // at DroQ's learning rate (3e-4, the agent test's small actor) and at CrossQ's (1e-3: 49.7 → 0.28 in a
  // training run). 0 = the policy acts as initialised (Algorithm 1 and the released code).
  int fit_steps = 1000;
  int reset_interval = 800000;  // ∇_M: networks re-initialised when steps since the last shrink (or
                                // reset) × utd exceed this; 0 = never. 800 000 / utd 20 = 40 000 calm
                                // steps, the paper's reset at 40k steps
  std::string penalty = "hinge";  // "hinge" = σ Σ max(0, |aᵢ| − A) (paper); "gated_l1" = σ ‖a‖₁ when any
                                  // |aᵢ| > A (released code)
  double penalty_weight = 10.0;                              // σ
  std::array<double, 3> restricted_range = {0.2, 0.4, 0.4};  // rad around the nominal pose (hip, thigh, calf)
};

}  // namespace aprl
