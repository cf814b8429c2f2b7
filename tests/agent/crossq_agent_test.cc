#include "aprl/agent/crossq_agent.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aprl/agent/agent_state.h"
#include "aprl/agent/droq_agent.h"
#include "aprl/core/error.h"
#include "testing/gradient_check.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;
using testing::RandomMatrix;

constexpr int kObs = 4, kAct = 2, kBatch = 6;

AgentSettings SmallSettings() {
  AgentSettings s;
  s.algorithm = "crossq";
  s.crossq.common.batch_size = kBatch;
  s.crossq.common.actor_hidden = {10, 9};
  s.crossq.common.critic_hidden = {10, 9};
  s.crossq.renorm_warmup = 4;
  s.dynamics_hidden = {10, 9};
  s.threads = 1;
  return s;
}

TransitionBatch RandomBatch(int n, unsigned seed) {
  TransitionBatch b;
  b.Resize(kObs, kAct, n);
  b.observation = RandomMatrix(kObs, n, seed);
  b.action = RandomMatrix(kAct, n, seed + 1, 0.9f);
  b.reward = RandomMatrix(1, n, seed + 2);
  b.mask = (RandomMatrix(1, n, seed + 3).array() > -0.6f).cast<float>();
  b.next_observation = RandomMatrix(kObs, n, seed + 4);
  return b;
}

struct Target {
  TransitionBatch batch = RandomBatch(kBatch, 10);
  Eigen::MatrixXf next_action = RandomMatrix(kAct, kBatch, 20, 0.9f);
  Eigen::RowVectorXf next_log_prob = RandomMatrix(1, kBatch, 21);
  CriticTargetInputs inputs() const {
    return {batch.next_observation, next_action, next_log_prob, batch.reward, batch.mask, 0.3f};
  }
};

ParameterList CriticParameters(CrossqCritics& critics) {
  ParameterList params;
  for (int k = 0; k < critics.size(); ++k) {
    const ParameterList& p = critics.critic(k).parameters();
    params.insert(params.end(), p.begin(), p.end());
  }
  return params;
}

// The bootstrap target y = r + γ m (min_k Q_k(s', a') − α log π) of the last joint pass.
Eigen::RowVectorXf TargetOfLastPass(const CrossqCritics& critics, const Target& t) {
  Eigen::RowVectorXf next = critics.last_joint_output(0).rightCols(kBatch);
  for (int k = 1; k < critics.size(); ++k)
    next = next.cwiseMin(critics.last_joint_output(k).rightCols(kBatch));
  return t.batch.reward.array() +
         0.99f * t.batch.mask.array() * (next.array() - 0.3f * t.next_log_prob.array());
}

// The critic loss's gradient against central differences of 0.5 Σ_k mean_b (Q_k(s, a) − y)² with y held at
// its value (it is a stop-gradient) and Q_k(s, a) from the joint pass in training mode, whose batch
// statistics include the (s', a') half: during the warm-up (plain batch normalisation), and after it with
// running statistics so far from the batches' that every layer's r and d sit at their clip (constants, so
// the differences measure the gradient the renormalisation's stop-gradient defines).
void ExpectCriticGradientsMatch(bool renormalising) {
  CrossqAgent agent(kObs, kAct, SmallSettings(), 1);
  CrossqCritics& critics = agent.critics();
  if (renormalising) {
    for (int k = 0; k < critics.size(); ++k) {
      for (BatchRenorm& r : critics.critic(k).renorms()) {
        r.set_steps(100);
        r.running_mean.value.setConstant(1e4f);
        r.running_var.value.setConstant(1e6f);
      }
    }
  }
  const Target t;
  const float analytic_loss = critics.Gradients(t.batch.observation, t.batch.action, t.inputs());
  const Eigen::RowVectorXf y = TargetOfLastPass(critics, t);
  Eigen::MatrixXf joint(kObs + kAct, 2 * kBatch);
  joint << t.batch.observation, t.batch.next_observation, t.batch.action, t.next_action;
  MlpWorkspace ws;
  auto loss = [&] {
    double sum = 0;
    for (int k = 0; k < critics.size(); ++k) {
      critics.critic(k).Forward(joint, ws, nullptr, NormMode::kTraining);
      sum += 0.5 * (ws.output.leftCols(kBatch) - y).cast<double>().squaredNorm() / kBatch;
    }
    return sum;
  };
  EXPECT_NEAR(loss(), analytic_loss, 1e-5 * analytic_loss);
  // After the warm-up the loss is a float sum through three renormalisations with large shifts (r and d at
  // their clips), whose rounding depends on the order of the products' sums, so on the processor: on an
  // AVX-512 host it reached 1.9e-3 on a gradient of 0 at the step of 1e-3 (a wider step meets more ReLU
  // kinks). The absolute floor covers that noise; the relative tolerance and the directional derivative
  // below still check every gradient of any size.
  testing::GradientCheckOptions options;
  if (renormalising) options.absolute_tolerance = 4e-3;
  testing::ExpectParameterGradientsMatch(CriticParameters(critics), loss, options);
  testing::ExpectDirectionalDerivativeMatches(CriticParameters(critics), loss);
}

TEST(CrossqCriticsTest, JointPassGradientsMatchFiniteDifferencesDuringTheWarmUp) {
  ExpectCriticGradientsMatch(false);
}

TEST(CrossqCriticsTest, JointPassGradientsMatchFiniteDifferencesWhenRenormalising) {
  ExpectCriticGradientsMatch(true);
}

TEST(CrossqCriticsTest, TheTargetComesFromTheJointPassAndTheLossIsHalfTheMeanSquaredError) {
  CrossqAgent agent(kObs, kAct, SmallSettings(), 2);
  CrossqCritics& critics = agent.critics();
  const Target t;
  const float loss = critics.Gradients(t.batch.observation, t.batch.action, t.inputs());
  const Eigen::RowVectorXf y = TargetOfLastPass(critics, t);
  double expected = 0;
  for (int k = 0; k < 2; ++k)
    expected += 0.5 * (critics.last_joint_output(k).leftCols(kBatch) - y).squaredNorm() / kBatch;
  EXPECT_NEAR(loss, expected, 1e-5 * expected);
}

TEST(CrossqCriticsTest, InEvalModeTheJointPassEqualsTwoSeparatePasses) {
  CrossqAgent agent(kObs, kAct, SmallSettings(), 3);
  Mlp& critic = agent.critics().critic(0);
  // Running statistics that are not the initial ones, from a few training steps.
  for (int i = 0; i < 3; ++i) agent.Update(RandomBatch(kBatch, 30 + i), nullptr);
  const TransitionBatch b = RandomBatch(kBatch, 40);
  Eigen::MatrixXf now(kObs + kAct, kBatch), next(kObs + kAct, kBatch), joint(kObs + kAct, 2 * kBatch);
  now << b.observation, b.action;
  next << b.next_observation, RandomMatrix(kAct, kBatch, 41, 0.9f);
  joint << now, next;
  MlpWorkspace ws_joint, ws_now, ws_next;
  critic.Forward(joint, ws_joint, nullptr, NormMode::kEval);
  critic.Forward(now, ws_now, nullptr, NormMode::kEval);
  critic.Forward(next, ws_next, nullptr, NormMode::kEval);
  EXPECT_TRUE(ws_joint.output.leftCols(kBatch).isApprox(ws_now.output, 1e-6f));
  EXPECT_TRUE(ws_joint.output.rightCols(kBatch).isApprox(ws_next.output, 1e-6f));
  // In training mode the statistics cover both halves, so the joint pass is not two separate ones.
  critic.Forward(joint, ws_joint, nullptr, NormMode::kTraining);
  critic.Forward(now, ws_now, nullptr, NormMode::kTraining);
  EXPECT_FALSE(ws_joint.output.leftCols(kBatch).isApprox(ws_now.output, 1e-3f));
}

TEST(CrossqAgentTest, TheActorAndTemperatureStepEveryPolicyDelayCriticSteps) {
  CrossqAgent agent(kObs, kAct, SmallSettings(), 4);
  const std::vector<int64_t> expected_actor_steps = {0, 0, 1, 1, 1, 2};
  for (size_t i = 0; i < expected_actor_steps.size(); ++i) {
    agent.Update(RandomBatch(kBatch, 50 + static_cast<unsigned>(i)), nullptr);
    EXPECT_EQ(agent.critics().optimizer(0).steps(), static_cast<int64_t>(i + 1));
    EXPECT_EQ(agent.actor().optimizer().steps(), expected_actor_steps[i]);
    EXPECT_EQ(agent.temperature().optimizer().steps(), expected_actor_steps[i]);
  }
  // The running statistics moved: one update per critic step, and per actor step for the actor's.
  EXPECT_EQ(agent.critics().critic(1).renorms().front().steps(), 6);
  EXPECT_EQ(agent.actor().network().renorms().back().steps(), 2);
  EXPECT_NE(agent.critics().critic(0).renorms()[1].running_mean.value, Eigen::MatrixXf::Zero(10, 1));
}

TEST(CrossqAgentTest, ThreadCountDoesNotChangeResults) {
  AgentSettings one = SmallSettings(), two = SmallSettings();
  two.threads = 2;
  CrossqAgent a(kObs, kAct, one, 5), b(kObs, kAct, two, 5);
  for (int i = 0; i < 4; ++i) {
    const TransitionBatch batch = RandomBatch(kBatch, 70 + i);
    const UpdateInfo ia = a.Update(batch, nullptr), ib = b.Update(batch, nullptr);
    EXPECT_EQ(ia.critic_loss, ib.critic_loss);
    EXPECT_EQ(ia.actor_loss, ib.actor_loss);
    EXPECT_EQ(ia.dynamics_loss, ib.dynamics_loss);
  }
  EXPECT_EQ(a.actor().network().parameters()[0]->value, b.actor().network().parameters()[0]->value);
}

TEST(CrossqAgentTest, StateSaveLoadContinuesBitExactlyWithTheStatisticsAndTheDelaysPhase) {
  const auto dir = std::filesystem::path(::testing::TempDir());
  CrossqAgent a(kObs, kAct, SmallSettings(), 7);
  for (int i = 0; i < 5; ++i) a.Update(RandomBatch(kBatch, 90 + i), nullptr);  // past the warm-up of 4
  SaveAgentState(a, dir / "crossq_state.safetensors");
  CrossqAgent b(kObs, kAct, SmallSettings(), 99);
  LoadAgent(b, dir / "crossq_state.safetensors");
  EXPECT_EQ(b.critic_steps(), 5);
  EXPECT_EQ(b.critics().critic(0).renorms()[2].steps(), 5);
  for (int i = 0; i < 3; ++i) {
    const TransitionBatch batch = RandomBatch(kBatch, 100 + i);
    const UpdateInfo ia = a.Update(batch, nullptr), ib = b.Update(batch, nullptr);
    EXPECT_EQ(ia.critic_loss, ib.critic_loss);
    EXPECT_EQ(ia.actor_loss, ib.actor_loss);
  }
  const Eigen::VectorXf obs = RandomMatrix(kObs, 1, 92);
  EXPECT_EQ(a.SampleAction(obs), b.SampleAction(obs));
  EXPECT_EQ(a.DeterministicAction(obs), b.DeterministicAction(obs));
}

TEST(CrossqAgentTest, EvaluationActsWithTheRunningStatistics) {
  CrossqAgent agent(kObs, kAct, SmallSettings(), 8);
  for (int i = 0; i < 6; ++i) agent.Update(RandomBatch(kBatch, 110 + i), nullptr);
  const Eigen::MatrixXf obs = RandomMatrix(kObs, 3, 120);
  // One observation alone and inside a batch: the same action, as no batch statistics are used.
  MlpWorkspace ws;
  const Eigen::MatrixXf together = agent.actor().DeterministicAction(obs, ws);
  for (int j = 0; j < 3; ++j)
    EXPECT_TRUE(agent.DeterministicAction(obs.col(j)).isApprox(together.col(j), 1e-6f));
  // and moving the running statistics moves the action
  const Eigen::VectorXf before = agent.DeterministicAction(obs.col(0));
  agent.actor().network().renorms()[0].running_mean.value.array() += 0.5f;
  EXPECT_FALSE(agent.DeterministicAction(obs.col(0)).isApprox(before, 1e-4f));
}

TEST(CrossqAgentTest, FilesOfTheOtherLearnerOrOtherWidthsAreRefusedNamingBoth) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "crossq_refusals";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  AgentSettings droq_settings = SmallSettings();
  droq_settings.algorithm = "droq";
  droq_settings.droq.common.actor_hidden = droq_settings.droq.common.critic_hidden = {10, 9};
  DroqAgent droq(kObs, kAct, droq_settings, 1);
  CrossqAgent crossq(kObs, kAct, SmallSettings(), 1);
  SaveAgentState(droq, dir / "droq.safetensors");
  SaveAgentNetworks(droq, dir / "droq_final");
  SaveAgentState(crossq, dir / "crossq.safetensors");
  auto error = [](const std::function<void()>& load) {
    try {
      load();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string state = error([&] { LoadAgent(crossq, dir / "droq.safetensors"); });
  EXPECT_THAT(state, HasSubstr("holds a droq agent"));
  EXPECT_THAT(state, HasSubstr("asks for a crossq agent"));
  EXPECT_THAT(error([&] { LoadAgentNetworks(crossq, dir / "droq_final"); }), HasSubstr("holds a droq agent"));
  EXPECT_THAT(error([&] { LoadAgent(droq, dir / "crossq.safetensors"); }), HasSubstr("holds a crossq agent"));
  AgentSettings wider = SmallSettings();
  wider.crossq.common.critic_hidden = {12, 9};
  CrossqAgent other(kObs, kAct, wider, 1);
  const std::string widths = error([&] { LoadAgent(other, dir / "crossq.safetensors"); });
  EXPECT_THAT(widths, HasSubstr("critic_hidden 10,9"));
  EXPECT_THAT(widths, HasSubstr("critic_hidden 12,9"));
}

}  // namespace
}  // namespace aprl
