// Transitions handed from the control thread to the learner thread of the real-time trainer. Each side
// holds the lock only for a push or a swap of vectors, so the control thread never waits for the learner's
// sampling or updates; the learner moves what it drains into its replay buffer.
#pragma once

#include <Eigen/Core>
#include <mutex>
#include <vector>

namespace aprl {

struct Transition {
  Eigen::VectorXf observation;
  Eigen::VectorXf action;
  float reward = 0;
  float discount = 1;  // 0 after a fall
  Eigen::VectorXf next_observation;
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
