// Settings of the evaluation protocol (DESIGN.md §5): the deterministic policy from a fixed start, per
// episode the mean forward velocity over a window, the time to cover a fixed path, and the falls.
#pragma once

#include <algorithm>

namespace aprl {

struct EvalSettings {
  int episodes = 3;
  double seconds = 20.0;           // window of the mean forward velocity, s
  double path_length = 4.0;        // m along the path's axis (+x from the start)
  double max_seconds = 60.0;       // an episode that has not covered the path by then ends, s
  double max_lateral_drift = 0.5;  // m off the path's axis; beyond it the robot is put back on the path
  bool report_finish_time = true;  // off where the paper reports velocity only (frozen joint)
  int seed = 1000;  // episode k draws its pushes and noise from seed + k, the same for every run compared
  // At the end of training (train.eval_seconds > 0) the run delivers in final/ the policy, of its last step
  // and its kept checkpoints, that walks fastest on validation episodes: a last step caught in a passing
  // collapse is not what a user deploys. Off: final/ holds the last step's policy.
  bool select_policy = true;
  int validation_seed = 500;  // validation episode k draws from validation_seed + k: never an evaluation's

  // Sets the velocity window, lengthening the cap where it is shorter (an episode lasts at least the window).
  void set_window(double window_seconds) {
    seconds = window_seconds;
    max_seconds = std::max(max_seconds, window_seconds);
  }
};

}  // namespace aprl
