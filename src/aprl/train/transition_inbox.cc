#include "aprl/train/transition_inbox.h"

namespace aprl {

void TransitionInbox::Push(Transition transition) {
  std::lock_guard lock(mutex_);
  pending_.push_back(std::move(transition));
}

std::vector<Transition> TransitionInbox::Drain() {
  std::vector<Transition> drained;
  std::lock_guard lock(mutex_);
  drained.swap(pending_);
  return drained;
}

}  // namespace aprl
