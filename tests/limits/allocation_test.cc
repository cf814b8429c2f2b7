// The limits' per-step work (surprise signal, soft limit, penalty, clipping, random actions) must not touch
// the heap once warmed up (on oneDNN: only its small bookkeeping). malloc calls are counted by
// testing/malloc_counter.h.
#include <gtest/gtest.h>

#include "aprl/limits/action_limits.h"
#include "aprl/limits/dynamics_surprise.h"
#include "aprl/limits/soft_limit.h"
#include "testing/malloc_counter.h"

namespace aprl {
namespace {

TEST(LimitsAllocationTest, PerStepWorkDoesNotAllocateAfterWarmUp) {
  constexpr int kObs = 59, kAct = 12;
  AgentSettings agent;
  DynamicsModel model(kObs, kAct, agent);
  Rng init(0, "init");
  model.Reinitialize(init);
  ReplayBuffer buffer(1000, kObs, kAct, 0);
  LimitsSettings settings;
  settings.error_normalization = "observation_std";
  DynamicsSurprise surprise(settings, kObs);
  SoftLimit limit(settings);
  ActionLimits limits(settings, Eigen::VectorXf::Ones(kAct), Eigen::VectorXf::Ones(kAct));
  LimitsSettings hard = settings;
  hard.mode = "hard";
  ActionLimits hard_limits(hard, Eigen::VectorXf::Ones(kAct), Eigen::VectorXf::Ones(kAct));
  Eigen::VectorXf s = Eigen::VectorXf::Constant(kObs, 0.1f), next = s, a = Eigen::VectorXf::Zero(kAct);
  Eigen::MatrixXf batch_obs = Eigen::MatrixXf::Zero(kObs, 256),
                  batch_act = Eigen::MatrixXf::Constant(kAct, 256, 0.5f);
  Eigen::RowVectorXf penalty;
  Eigen::MatrixXf gradient;
  Rng rng(1, "test");
  double sink = 0;
  auto step = [&](int t) {
    next[t % kObs] = static_cast<float>(t % 5);
    limits.RandomActionInto(limit.value(), 0.15, rng, a);
    hard_limits.ConstrainInPlace(a, limit.value());
    buffer.Insert(s.data(), a.data(), 0.0f, 1.0f, next.data());
    const double error = surprise.NewestError(model, s, a, next);
    const SoftLimitEvent event = limit.Observe(error, t % 50 == 0, 20);
    limits.Penalty(event.soft_limit)->Evaluate(batch_obs, batch_act, penalty, gradient);
    sink += surprise.RecentError(model, buffer) + ActionLimits::FractionOutside(batch_act, event.soft_limit);
    s = next;
  };
  for (int t = 0; t < 300; ++t) step(t);  // the recent batch reaches its 256 transitions
  long calls = 0;
  size_t largest = 0;
  {
    const testing::MallocCounter counter;
    for (int t = 300; t < 310; ++t) step(t);
    calls = counter.calls();
    largest = counter.largest();
  }
  if (agent.matmul == "eigen") {
    EXPECT_EQ(calls, 0);
  } else {  // the dynamics model's products on oneDNN
    EXPECT_LE(largest, testing::kOneDnnBookkeepingBytes);
  }
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace aprl
