#include "aprl/train/policy_snapshot.h"

#include <stdexcept>

namespace aprl {
namespace {

// Weights and normalisation statistics: a CrossQ actor acts with its running statistics.
ParameterList Tensors(const Actor& actor) {
  ParameterList tensors = actor.network().parameters();
  const ParameterList& statistics = actor.network().statistics();
  tensors.insert(tensors.end(), statistics.begin(), statistics.end());
  return tensors;
}

}  // namespace

void PolicySnapshot::Publish(Actor& actor) {
  const ParameterList params = Tensors(actor);
  std::lock_guard lock(mutex_);
  weights_.resize(params.size());
  for (size_t i = 0; i < params.size(); ++i) weights_[i] = params[i]->value;
  version_.fetch_add(1);
}

bool PolicySnapshot::TryTake(Actor& actor, uint64_t* version) {
  if (version_.load() <= *version) return false;
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return false;
  const ParameterList params = Tensors(actor);
  if (params.size() != weights_.size()) throw std::logic_error("PolicySnapshot: actor of another shape");
  for (size_t i = 0; i < params.size(); ++i) params[i]->value = weights_[i];
  *version = version_.load();
  return true;
}

}  // namespace aprl
