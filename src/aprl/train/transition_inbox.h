// Transitions handed from the control thread to the learner thread of the real-time trainer. Each side
// holds the lock only for a push or a swap of vectors, so the control thread never waits for the learner's
// sampling or updates; the learner moves what it drains into its replay buffer.
#pragma once

#include <Eigen/Core>
#include <mutex>
#include <vector>

#include "aprl/task/walk_reward.h"

namespace aprl {

// One control step as the learner needs it: the transition for the replay buffer, and what the metrics
// and the counters record about the step and the episode it may end.
struct Transition {
  bool is_step = true;  // false: only an episode end (a pause or a stop cut the episode between steps)
  Eigen::VectorXf observation;
  Eigen::VectorXf action;  // as constrained by the soft limit (the agent's action)
  float reward = 0;
  float discount = 1;  // 0 after a fall
  Eigen::VectorXf next_observation;
  bool fell = false;
  double forward_velocity = 0;  // m/s, body-frame x: the odometry's where a stream runs, else estimated
  RewardTerms reward_terms{};
  double soft_limit = 0;         // A the action was taken under
  double lateness_ms = 0;        // how late the step's control deadline was met
  int64_t missed_deadlines = 0;  // of the control thread so far
  bool episode_end = false;      // the episode ended with this step (fall, truncation, stop or pause)
  double episode_return = 0;     // of the ended episode
  int episode_length = 0;
};

class TransitionInbox {
 public:
  // Control thread: adds one transition.
  void Push(Transition transition);
  // Learner thread: everything pushed since the last call, oldest first.
  std::vector<Transition> Drain();

 private:
  std::mutex mutex_;
  std::vector<Transition> pending_;
};

}  // namespace aprl
