// The evaluation protocol of DESIGN.md §5 on the simulated Go1: the deterministic action tanh(μ), inside
// the method's action space, from a fixed start, for eval.episodes episodes. Per episode: the mean forward
// velocity over eval.seconds, the time to cover eval.path_length along +x (capped at eval.max_seconds),
// and the falls. After a fall, or a drift more than eval.max_lateral_drift off the path, the robot is put
// back on the path at its progress point and the clock keeps running (the paper's manual reset).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "aprl/agent/agent.h"
#include "aprl/train/config.h"

namespace aprl {

struct EpisodeEval {
  double forward_velocity_mps = 0;  // true body-frame forward velocity, mean over the velocity window
  bool finished = false;            // covered the path before eval.max_seconds
  double finish_time_s = 0;         // time to cover the path; eval.max_seconds when not finished
  double progress_m = 0;            // along the path (world x) at the end of the velocity window
  double body_distance_m = 0;       // the body-frame forward velocity integrated over the velocity window
  int64_t falls = 0;
  int64_t drifts = 0;        // put back on the path after drifting off it
  int64_t sim_warnings = 0;  // MuJoCo instabilities (put back, not counted as falls)
  double seconds = 0;        // simulated length of the episode

  // World-x progress over body-frame distance: 1 for a straight walk along +x, less for one that turns
  // (put-backs keep the progress made); NaN when the body did not move forwards.
  double straight_fraction() const;
};

struct MeanStd {
  double mean = 0;
  double std = 0;  // sample standard deviation (n − 1); 0 for one episode
};

struct PolicyEval {
  std::string scenario;  // a name for the table and file ("flat", ...), as the caller gave it
  EvalSettings settings;
  std::vector<EpisodeEval> episodes;

  MeanStd forward_velocity() const;
  MeanStd finish_time() const;
  MeanStd falls() const;
  MeanStd drifts() const;
  MeanStd straight_fraction() const;
};

// Runs the protocol with the robot, task and action space of `config` and the settings config.eval.
// Episode k draws pushes and observation noise from eval.seed + k, so every policy meets the same ones.
PolicyEval EvaluatePolicy(const Config& config, Agent& agent, const std::string& scenario);

// One object: scenario, settings, per-episode values and the mean/std of forward_velocity_mps,
// finish_time_s (null where the scenario reports velocity only), falls, drifts and straight_fraction.
nlohmann::json ToJson(const PolicyEval& eval);
// A table with one row per episode and a mean ± std row.
std::string Table(const PolicyEval& eval);
// One line: velocity, finish time and falls as mean ± std.
std::string Summary(const PolicyEval& eval);

}  // namespace aprl
