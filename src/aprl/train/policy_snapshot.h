// The actor's weights passed from the learner thread to the control thread of the real-time trainer
// without the control thread ever waiting: the learner publishes a new version under a mutex; the control
// thread copies one only when it gets the mutex at once, else it goes on acting with the weights it has.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include "aprl/agent/actor.h"

namespace aprl {

class PolicySnapshot {
 public:
  // Learner: copies `actor`'s weights and normalisation statistics as the next version.
  void Publish(Actor& actor);
  // Control: when a version newer than *version is there and the lock is free now, copies it into `actor`,
  // sets *version and returns true; otherwise returns false at once.
  bool TryTake(Actor& actor, uint64_t* version);
  uint64_t version() const { return version_.load(); }

 private:
  std::mutex mutex_;
  std::vector<Eigen::MatrixXf> weights_;
  std::atomic<uint64_t> version_{0};
};

}  // namespace aprl
