// Proof that each learner learns: the pendulum swing-up, trained from scratch within a CI-sized budget, to
// the same threshold for DroQ and for CrossQ.
#include <gtest/gtest.h>

#include "aprl/agent/agent.h"
#include "aprl/agent/replay_buffer.h"
#include "pendulum.h"

namespace aprl {
namespace {

using testing::Pendulum;

double EvaluateReturn(Agent& agent, int episodes, uint64_t seed) {
  Pendulum env(seed);
  double total = 0;
  for (int e = 0; e < episodes; ++e) {
    Eigen::VectorXf obs = env.Reset();
    while (!env.done()) {
      total += env.Step(agent.DeterministicAction(obs)[0]);
      obs = env.Observation();
    }
  }
  return total / episodes;
}

// Trains `s` for 9 000 steps (1 000 of them random) and checks the deterministic policy's return.
void ExpectSwingUp(AgentSettings s) {
  s.dynamics_hidden = {64, 64};
  s.target_entropy = -1.0;
  s.threads = 1;
  const int kRandomSteps = 1000, kSteps = 9000;
  const std::unique_ptr<Agent> agent = MakeAgent(Pendulum::kObsDim, Pendulum::kActionDim, s, 0);
  ReplayBuffer buffer(kSteps, Pendulum::kObsDim, Pendulum::kActionDim, 0);
  Pendulum env(1);
  Rng explore(0, "uniform");
  TransitionBatch batch;
  // Holding a = 0 scores about −1200 per episode (the pendulum mostly hangs); the threshold −400 needs a
  // swing-up and balance in nearly every episode.
  const double before = EvaluateReturn(*agent, 10, 7);
  Eigen::VectorXf obs = env.Reset();
  for (int step = 0; step < kSteps; ++step) {
    Eigen::VectorXf action(1);
    if (step < kRandomSteps) {
      action[0] = static_cast<float>(explore.Uniform(-1.0, 1.0));
    } else {
      action = agent->SampleAction(obs);
    }
    const float reward = static_cast<float>(env.Step(action[0]));
    const Eigen::VectorXf next = env.Observation();
    buffer.Insert(obs.data(), action.data(), reward, /*mask=*/1.0f,
                  next.data());  // time limits are no terminals
    obs = env.done() ? env.Reset() : next;
    if (step >= kRandomSteps) {
      buffer.Sample(agent->samples_per_update(), &batch);
      agent->Update(batch, nullptr);
    }
  }
  const double after = EvaluateReturn(*agent, 10, 7);
  std::printf("%s: pendulum mean return over 10 episodes: before %.1f, after %.1f\n", s.algorithm.c_str(),
              before, after);
  EXPECT_LT(before, -700.0);
  EXPECT_GT(after, -400.0);
}

AgentSettings SmallDroq() {
  AgentSettings s;
  s.droq.common.utd = 2;
  s.droq.common.batch_size = 128;
  s.droq.common.actor_hidden = s.droq.common.critic_hidden = {64, 64};
  s.droq.common.actor_lr = s.droq.common.critic_lr = s.droq.common.temperature_lr = 1e-3;
  return s;
}

TEST(LearningTest, DroqSwingsUpThePendulum) { ExpectSwingUp(SmallDroq()); }

// The same with the critics' products in BF16 (issue 18's learning check, besides the Go1 runs).
TEST(LearningTest, DroqSwingsUpThePendulumWithBf16Critics) {
  if (!MatmulKernelAvailable(MatmulKernel::kOneDnnBf16)) GTEST_SKIP() << "this build has no oneDNN";
  AgentSettings s = SmallDroq();
  s.matmul = "onednn_bf16";
  ExpectSwingUp(s);
}

// CrossQ at its own defaults (utd 1, lr 1e-3, β1 0.5, policy delay 3), the layers and batch of the DroQ test.
TEST(LearningTest, CrossqSwingsUpThePendulum) {
  AgentSettings s;
  s.algorithm = "crossq";
  s.crossq.common.batch_size = 128;
  s.crossq.common.actor_hidden = s.crossq.common.critic_hidden = {64, 64};
  ExpectSwingUp(s);
}

}  // namespace
}  // namespace aprl
