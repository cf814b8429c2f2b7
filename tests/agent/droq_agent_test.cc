#include "aprl/agent/droq_agent.h"

#include <gtest/gtest.h>

#include "aprl/agent/agent_state.h"
#include "aprl/core/error.h"
#include "testing/gradient_check.h"

namespace aprl {
namespace {

using testing::RandomMatrix;

constexpr int kObs = 4, kAct = 2, kBatch = 6;

AgentSettings SmallSettings() {
  AgentSettings s;
  s.droq.common.utd = 3;
  s.droq.common.batch_size = kBatch;
  s.droq.common.actor_hidden = {10, 9};
  s.droq.common.critic_hidden = {10, 9};
  s.dynamics_hidden = {10, 9};
  s.droq.critic_dropout = 0.1;  // high enough that masks matter in a small batch
  s.threads = 1;
  return s;
}

TransitionBatch RandomBatch(int n, unsigned seed) {
  TransitionBatch b;
  b.Resize(kObs, kAct, n);
  b.observation = RandomMatrix(kObs, n, seed);
  b.action = RandomMatrix(kAct, n, seed + 1, 0.9f);
  b.reward = RandomMatrix(1, n, seed + 2);
  b.mask = (RandomMatrix(1, n, seed + 3).array() > -0.6f).cast<float>();  // some terminal transitions
  b.next_observation = RandomMatrix(kObs, n, seed + 4);
  return b;
}

// A smooth (C¹) penalty for the gradient check: 5 Σ max(0, |a| − 0.3)².
class QuadraticHingePenalty : public ActionPenalty {
 public:
  void Evaluate(const Eigen::MatrixXf&, const Eigen::MatrixXf& a, Eigen::RowVectorXf& penalty,
                Eigen::MatrixXf& gradient) const override {
    const Eigen::ArrayXXf excess = (a.array().abs() - 0.3f).max(0.0f);
    penalty = 5.0f * excess.square().colwise().sum();
    gradient = (10.0f * excess * a.array().sign()).matrix();
  }
};

std::vector<Rng::State> DropoutStates(CriticEnsemble& c) {
  std::vector<Rng::State> s;
  for (int k = 0; k < c.size(); ++k) s.push_back(c.dropout_rng(k).state());
  return s;
}

void RestoreDropout(CriticEnsemble& c, const std::vector<Rng::State>& s) {
  for (int k = 0; k < c.size(); ++k) c.dropout_rng(k).set_state(s[k]);
}

TEST(CriticEnsembleTest, LossGradientsMatchFiniteDifferences) {
  DroqAgent agent(kObs, kAct, SmallSettings(), 1);
  CriticEnsemble& critics = agent.critics();
  const TransitionBatch b = RandomBatch(kBatch, 10);
  const Eigen::MatrixXf next_action = RandomMatrix(kAct, kBatch, 20, 0.9f);
  const Eigen::RowVectorXf next_log_prob = RandomMatrix(1, kBatch, 21);
  const CriticTargetInputs target{b.next_observation, next_action, next_log_prob, b.reward, b.mask, 0.3f};
  const auto states = DropoutStates(critics);
  auto loss = [&] {
    RestoreDropout(critics, states);
    return static_cast<double>(critics.Gradients(b.observation, b.action, target));
  };
  loss();
  ParameterList params;
  for (int k = 0; k < critics.size(); ++k) {
    const ParameterList& p = critics.critic(k).parameters();
    params.insert(params.end(), p.begin(), p.end());
  }
  testing::ExpectParameterGradientsMatch(params, loss);
  loss();
  testing::ExpectDirectionalDerivativeMatches(params, loss);
}

TEST(CriticEnsembleTest, EqualsTwoSeparateCritics) {
  AgentSettings settings = SmallSettings();
  DroqAgent agent(kObs, kAct, settings, 2);
  CriticEnsemble& ensemble = agent.critics();
  const TransitionBatch b = RandomBatch(kBatch, 30);
  const Eigen::MatrixXf next_action = RandomMatrix(kAct, kBatch, 40, 0.9f);
  const Eigen::RowVectorXf next_log_prob = RandomMatrix(1, kBatch, 41);
  const float alpha = 0.2f;

  // The same computation with two stand-alone networks and copies of each member's generator.
  const MlpSpec spec = ensemble.critic(0).spec();
  Eigen::MatrixXf input(kObs + kAct, kBatch), next_input(kObs + kAct, kBatch);
  input << b.observation, b.action;
  next_input << b.next_observation, next_action;
  std::vector<Mlp> critics, targets;
  std::vector<Rng> rngs;
  std::vector<MlpWorkspace> ws(2), target_ws(2);
  for (int k = 0; k < 2; ++k) {
    critics.emplace_back(spec, "c");
    targets.emplace_back(spec, "t");
    CopyValues(ensemble.critic(k).parameters(), critics[k].parameters());
    CopyValues(ensemble.target(k).parameters(), targets[k].parameters());
    rngs.push_back(ensemble.dropout_rng(k));
    targets[k].Forward(next_input, target_ws[k], &rngs[k]);
  }
  const Eigen::RowVectorXf min_target = target_ws[0].output.cwiseMin(target_ws[1].output);
  const Eigen::RowVectorXf y =
      b.reward.array() + 0.99f * b.mask.array() * (min_target.array() - alpha * next_log_prob.array());
  double squared_error = 0;
  for (int k = 0; k < 2; ++k) {
    critics[k].Forward(input, ws[k], &rngs[k]);
    Eigen::MatrixXf d = ws[k].output - y;
    squared_error += d.squaredNorm();
    d *= 2.0f / (2 * kBatch);
    critics[k].Backward(input, d, ws[k], true);
  }

  const CriticTargetInputs target{b.next_observation, next_action, next_log_prob, b.reward, b.mask, alpha};
  const float loss = ensemble.Gradients(b.observation, b.action, target);
  EXPECT_FLOAT_EQ(loss, static_cast<float>(squared_error / (2 * kBatch)));
  for (int k = 0; k < 2; ++k) {
    for (size_t i = 0; i < critics[k].parameters().size(); ++i) {
      EXPECT_TRUE(ensemble.critic(k).parameters()[i]->grad.isApprox(critics[k].parameters()[i]->grad, 1e-6f))
          << "member " << k << " " << ensemble.critic(k).parameters()[i]->name;
    }
  }
}

TEST(DroqAgentTest, ActorLossWithPenaltyGradientsMatchFiniteDifferences) {
  DroqAgent agent(kObs, kAct, SmallSettings(), 3);
  const QuadraticHingePenalty penalty;
  const Eigen::MatrixXf obs = RandomMatrix(kObs, kBatch, 50);
  const Eigen::MatrixXf noise = RandomMatrix(kAct, kBatch, 51, 1.5f);
  const auto states = DropoutStates(agent.critics());
  UpdateInfo info;
  auto loss = [&] {
    RestoreDropout(agent.critics(), states);
    return static_cast<double>(agent.ActorGradients(obs, noise, &penalty, info));
  };
  loss();
  EXPECT_GT(info.penalty, 0.0f);  // the penalty is really exercised
  // Entry-wise within the resolution of a float loss, and exactly along the whole gradient.
  testing::ExpectParameterGradientsMatch(agent.actor().network().parameters(), loss,
                                         {.relative_tolerance = 5e-2, .absolute_tolerance = 1e-3});
  loss();
  testing::ExpectDirectionalDerivativeMatches(agent.actor().network().parameters(), loss);
}

TEST(DroqAgentTest, TemperatureLossGradient) {
  Temperature t(0.1f, -2.0f, 3e-4f);
  auto loss = [&] { return static_cast<double>(std::exp(t.log_alpha().value(0, 0)) * (1.5f - (-2.0f))); };
  const float before = t.log_alpha().value(0, 0);
  t.Update(1.5f);  // leaves the analytic gradient in log_alpha.grad
  t.log_alpha().value(0, 0) = before;
  testing::ExpectParameterGradientsMatch({&t.log_alpha()}, loss);
  t.Update(1.5f);
  EXPECT_LT(t.log_alpha().value(0, 0), before);  // entropy above target: α shrinks
}

TEST(DroqAgentTest, DynamicsLossGradientsMatchFiniteDifferences) {
  DroqAgent agent(kObs, kAct, SmallSettings(), 4);
  const TransitionBatch b = RandomBatch(kBatch, 60);
  auto loss = [&] {
    return static_cast<double>(agent.dynamics().Gradients(b.observation, b.action, b.next_observation));
  };
  loss();
  testing::ExpectParameterGradientsMatch(agent.dynamics().network().parameters(), loss);
  loss();
  testing::ExpectDirectionalDerivativeMatches(agent.dynamics().network().parameters(), loss);
  Eigen::RowVectorXf errors;
  agent.dynamics().PredictionErrors(b.observation, b.action, b.next_observation, errors);
  EXPECT_NEAR(errors.mean(), loss(), 1e-5);
}

TEST(DroqAgentTest, ThreadCountDoesNotChangeResults) {
  AgentSettings one = SmallSettings(), two = SmallSettings();
  two.threads = 2;
  DroqAgent a(kObs, kAct, one, 5), b(kObs, kAct, two, 5);
  const QuadraticHingePenalty penalty;
  for (int i = 0; i < 3; ++i) {
    const TransitionBatch batch = RandomBatch(3 * kBatch, 70 + i);
    const UpdateInfo ia = a.Update(batch, &penalty), ib = b.Update(batch, &penalty);
    EXPECT_EQ(ia.critic_loss, ib.critic_loss);
    EXPECT_EQ(ia.actor_loss, ib.actor_loss);
  }
  EXPECT_EQ(a.actor().network().parameters()[0]->value, b.actor().network().parameters()[0]->value);
  EXPECT_EQ(a.critics().target(1).parameters()[2]->value, b.critics().target(1).parameters()[2]->value);
}

TEST(DroqAgentTest, ReinitializeRestoresFreshNetworksAndTemperature) {
  DroqAgent agent(kObs, kAct, SmallSettings(), 6);
  const Eigen::MatrixXf before = agent.actor().network().parameters()[0]->value;
  agent.Update(RandomBatch(3 * kBatch, 80), nullptr);
  EXPECT_NE(agent.actor().network().parameters()[0]->value, before);
  EXPECT_GT(agent.critics().optimizer(0).steps(), 0);
  agent.Reinitialize();
  EXPECT_NE(agent.actor().network().parameters()[0]->value, before);  // a new draw, not the old weights
  EXPECT_EQ(agent.critics().optimizer(0).steps(), 0);
  EXPECT_EQ(agent.actor().optimizer().steps(), 0);
  EXPECT_FLOAT_EQ(agent.temperature().value(), 0.1f);
  EXPECT_EQ(agent.critics().critic(0).parameters()[0]->value, agent.critics().target(0).parameters()[0]->value);
}

TEST(DroqAgentTest, StateSaveLoadContinuesBitExactly) {
  const auto dir = std::filesystem::path(::testing::TempDir());
  DroqAgent a(kObs, kAct, SmallSettings(), 7);
  a.Update(RandomBatch(3 * kBatch, 90), nullptr);
  SaveAgentState(a, dir / "state.safetensors");
  DroqAgent b(kObs, kAct, SmallSettings(), 99);
  LoadAgent(b, dir / "state.safetensors");
  const TransitionBatch batch = RandomBatch(3 * kBatch, 91);
  const UpdateInfo ia = a.Update(batch, nullptr), ib = b.Update(batch, nullptr);
  EXPECT_EQ(ia.critic_loss, ib.critic_loss);
  EXPECT_EQ(ia.actor_loss, ib.actor_loss);
  EXPECT_EQ(ia.dynamics_loss, ib.dynamics_loss);
  const Eigen::VectorXf obs = RandomMatrix(kObs, 1, 92);
  EXPECT_EQ(a.SampleAction(obs), b.SampleAction(obs));
}

TEST(DroqAgentTest, WeightsFileLoadsWeightsAndRefusesOtherSizes) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "weights.safetensors";
  DroqAgent a(kObs, kAct, SmallSettings(), 8);
  SaveAgentWeights(a, path);
  DroqAgent b(kObs, kAct, SmallSettings(), 9);
  LoadAgent(b, path);
  const Eigen::VectorXf obs = RandomMatrix(kObs, 1, 93);
  EXPECT_EQ(a.DeterministicAction(obs), b.DeterministicAction(obs));
  AgentSettings wider = SmallSettings();
  wider.droq.common.critic_hidden = {12, 9};
  DroqAgent c(kObs, kAct, wider, 9);
  try {
    LoadAgent(c, path);
    FAIL() << "a file with other layer sizes must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("critic_hidden"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aprl
