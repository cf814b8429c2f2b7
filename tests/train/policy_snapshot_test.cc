#include "aprl/train/policy_snapshot.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "aprl/core/random.h"

namespace aprl {
namespace {

ActorSpec Small() { return ActorSpec{.hidden = {16, 16}}; }

bool SameWeights(Actor& a, Actor& b) {
  const ParameterList &pa = a.network().parameters(), &pb = b.network().parameters();
  for (size_t i = 0; i < pa.size(); ++i) {
    if (pa[i]->value != pb[i]->value) return false;
  }
  return true;
}

TEST(PolicySnapshotTest, ControlTakesEachNewVersionOnce) {
  Actor learner(8, 3, Small()), control(8, 3, Small());
  Rng rng(1), other(2);
  learner.Reinitialize(rng);
  control.Reinitialize(other);
  PolicySnapshot snapshot;
  uint64_t version = 0;
  EXPECT_FALSE(snapshot.TryTake(control, &version));  // nothing published yet
  snapshot.Publish(learner);
  EXPECT_TRUE(snapshot.TryTake(control, &version));
  EXPECT_EQ(version, 1u);
  EXPECT_TRUE(SameWeights(learner, control));
  EXPECT_FALSE(snapshot.TryTake(control, &version));  // already has it
  learner.Reinitialize(rng);
  snapshot.Publish(learner);
  EXPECT_FALSE(SameWeights(learner, control));
  EXPECT_TRUE(snapshot.TryTake(control, &version));
  EXPECT_EQ(version, 2u);
  EXPECT_TRUE(SameWeights(learner, control));
}

TEST(PolicySnapshotTest, ControlNeverWaitsForABusyLearner) {
  Actor learner(8, 3, Small()), control(8, 3, Small());
  Rng rng(1);
  learner.Reinitialize(rng);
  PolicySnapshot snapshot;
  std::atomic<bool> publishing{true};
  std::thread busy([&] {  // publishes as fast as it can for 200 ms
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
    while (std::chrono::steady_clock::now() < until) snapshot.Publish(learner);
    publishing = false;
  });
  uint64_t version = 0;
  int taken = 0;
  double longest_ms = 0;
  while (publishing) {
    const auto start = std::chrono::steady_clock::now();
    taken += snapshot.TryTake(control, &version) ? 1 : 0;
    longest_ms =
        std::max(longest_ms,
                 std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  busy.join();
  EXPECT_GT(taken, 0);
  EXPECT_TRUE(SameWeights(learner, control));  // every copy was whole
  // never a wait for the publisher's 200 ms loop; the bound leaves room for the scheduler, which took this
  // thread away for 20.03 ms once on a loaded 2-core machine
  EXPECT_LT(longest_ms, 100.0);
}

}  // namespace
}  // namespace aprl
