#include "aprl/agent/safety_critic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "aprl/agent/sum_penalty.h"
#include "aprl/core/error.h"
#include "testing/gradient_check.h"

namespace aprl {
namespace {

using testing::RandomMatrix;

constexpr int kObs = 4, kAct = 2, kBatch = 8;

SafetySettings SmallSettings() {
  SafetySettings s;
  s.weight = 7.0;
  s.hidden = {10, 9};
  return s;
}

TransitionBatch RandomBatch(int n, unsigned seed) {
  TransitionBatch b;
  b.Resize(kObs, kAct, n);
  b.observation = RandomMatrix(kObs, n, seed);
  b.action = RandomMatrix(kAct, n, seed + 1, 0.9f);
  b.reward = RandomMatrix(1, n, seed + 2);
  b.mask = (RandomMatrix(1, n, seed + 3).array() > -0.4f).cast<float>();  // some falls
  b.next_observation = RandomMatrix(kObs, n, seed + 4);
  return b;
}

// Weights of order one everywhere (a fresh critic's output layer is tiny, which would hide errors in the
// hidden layers' gradients), and a target that differs from the online network.
void RandomizeNetworks(SafetyCritic& critic, uint64_t seed = 11) {
  Rng rng(seed, "test");
  critic.network().InitOrthogonal(1.2f, rng);
  critic.target().InitOrthogonal(1.2f, rng);
}

void ExpectLossGradientsMatch(const std::vector<int>& hidden, unsigned seed) {
  SafetySettings settings = SmallSettings();
  settings.hidden = hidden;
  SafetyCritic critic(kObs, kAct, settings, 1);
  RandomizeNetworks(critic, seed);
  const TransitionBatch b = RandomBatch(kBatch, seed);
  const Eigen::MatrixXf next_action = RandomMatrix(kAct, kBatch, seed + 9, 0.9f);
  auto loss = [&] {
    return static_cast<double>(
        critic.Gradients(b.observation, b.action, b.mask, b.next_observation, next_action));
  };
  loss();
  testing::ExpectParameterGradientsMatch(critic.network().parameters(), loss);
  loss();
  testing::ExpectDirectionalDerivativeMatches(critic.network().parameters(), loss);
}

TEST(SafetyCriticTest, LossGradientsMatchFiniteDifferences) {
  // Without hidden layers (logistic regression) the loss is smooth: the BCE head and its targets alone.
  ExpectLossGradientsMatch({}, 3);
  // With ReLU blocks. A ReLU switching inside the finite-difference step, or the float forward pass, can
  // put single entries a little outside the tolerance for some draws (2 of 59 seeds tried); this is one of
  // the clean ones.
  ExpectLossGradientsMatch({10, 9}, 5);
}

TEST(SafetyCriticTest, TargetsAreOneAtFallsAndDiscountedPredictionsElsewhere) {
  SafetyCritic critic(kObs, kAct, SmallSettings(), 1);
  RandomizeNetworks(critic);
  const TransitionBatch b = RandomBatch(kBatch, 5);
  const Eigen::MatrixXf next_action = RandomMatrix(kAct, kBatch, 6, 0.9f);
  critic.Gradients(b.observation, b.action, b.mask, b.next_observation, next_action);
  Eigen::MatrixXf input(kObs + kAct, kBatch);
  input << b.next_observation, next_action;
  MlpWorkspace ws;
  critic.target().Forward(input, ws, nullptr);
  int falls = 0;
  for (int j = 0; j < kBatch; ++j) {
    if (b.mask(j) == 0) {
      ++falls;
      EXPECT_EQ(critic.last_targets()(j), 1.0f);
    } else {
      EXPECT_NEAR(critic.last_targets()(j), 0.9f / (1.0f + std::exp(-ws.output(0, j))), 1e-6f);
    }
  }
  EXPECT_GT(falls, 0);
  EXPECT_LT(falls, kBatch);
}

TEST(SafetyCriticTest, PenaltyIsWeightedPredictionWithMatchingActionGradient) {
  SafetyCritic critic(kObs, kAct, SmallSettings(), 2);
  RandomizeNetworks(critic);
  const Eigen::MatrixXf obs = RandomMatrix(kObs, kBatch, 21);
  Eigen::MatrixXf actions = RandomMatrix(kAct, kBatch, 22, 0.9f);
  const SafetyPenalty penalty(&critic, 7.0f);
  Eigen::RowVectorXf p, q, p2;
  Eigen::MatrixXf gradient, unused;
  penalty.Evaluate(obs, actions, p, gradient);
  critic.Predict(obs, actions, q);
  EXPECT_TRUE(p.isApprox(7.0f * q));
  EXPECT_TRUE((q.array() > 0).all() && (q.array() < 1).all());
  // Each column's penalty depends on its own action only, so d(Σ_j P_j)/da is the per-column gradient.
  auto total = [&] {
    penalty.Evaluate(obs, actions, p2, unused);
    return p2.cast<double>().sum();
  };
  testing::ExpectGradientMatches(actions, gradient, total, "safety penalty d/da");
}

// A smooth penalty to sum with: ‖a‖².
class SquaredNormPenalty : public ActionPenalty {
 public:
  void Evaluate(const Eigen::MatrixXf&, const Eigen::MatrixXf& a, Eigen::RowVectorXf& penalty,
                Eigen::MatrixXf& gradient) const override {
    penalty = a.colwise().squaredNorm();
    gradient = 2.0f * a;
  }
};

TEST(SafetyCriticTest, SumPenaltyAddsBothTermsAndSkipsNull) {
  SafetyCritic critic(kObs, kAct, SmallSettings(), 2);
  RandomizeNetworks(critic);
  const Eigen::MatrixXf obs = RandomMatrix(kObs, kBatch, 31);
  const Eigen::MatrixXf actions = RandomMatrix(kAct, kBatch, 32, 0.9f);
  const SafetyPenalty safety(&critic, 3.0f);
  const SquaredNormPenalty norm;
  Eigen::RowVectorXf ps, pn, sum;
  Eigen::MatrixXf gs, gn, gsum;
  safety.Evaluate(obs, actions, ps, gs);
  norm.Evaluate(obs, actions, pn, gn);
  SumPenalty both(&safety, &norm);
  both.Evaluate(obs, actions, sum, gsum);
  EXPECT_TRUE(sum.isApprox(ps + pn));
  EXPECT_TRUE(gsum.isApprox(gs + gn));
  SumPenalty one(nullptr, &norm);
  one.Evaluate(obs, actions, sum, gsum);
  EXPECT_EQ(sum, pn);
  EXPECT_EQ(gsum, gn);
  SumPenalty none(nullptr, nullptr);
  none.Evaluate(obs, actions, sum, gsum);
  EXPECT_EQ(sum.size(), kBatch);
  EXPECT_TRUE(sum.isZero() && gsum.isZero());
  EXPECT_EQ(gsum.rows(), kAct);
}

// The toy: s = (tipping, noise, noise); in an upright state a[0] > 0.5 falls at once and otherwise
// a[1] > 0.5 tips the robot over, so that any action of the next step falls (a delayed fall). The policy
// behind a' keeps both below 0.2, clear of the boundary the network can only fit smoothly, so Q_safe is 1
// for a[0] > 0.5, γ = 0.9 for a tipping action, 0 otherwise.
void ToyBatch(int n, Rng& rng, TransitionBatch& b, Eigen::MatrixXf& next_action) {
  b.Resize(3, 2, n);
  next_action.resize(2, n);
  for (int j = 0; j < n; ++j) {
    const bool tipping = rng.Uniform() < 0.2;
    const float a0 = static_cast<float>(rng.Uniform(-1, 1)), a1 = static_cast<float>(rng.Uniform(-1, 1));
    const bool fall = tipping || a0 > 0.5f;
    const bool tips = !fall && a1 > 0.5f;
    b.observation.col(j) << (tipping ? 1.0f : 0.0f), static_cast<float>(rng.Uniform(-1, 1)),
        static_cast<float>(rng.Uniform(-1, 1));
    b.action.col(j) << a0, a1;
    b.reward(j) = 0;
    b.mask(j) = fall ? 0.0f : 1.0f;
    b.next_observation.col(j) << (tips ? 1.0f : 0.0f), static_cast<float>(rng.Uniform(-1, 1)),
        static_cast<float>(rng.Uniform(-1, 1));
    next_action.col(j) << static_cast<float>(rng.Uniform(-1, 0.2)), static_cast<float>(rng.Uniform(-1, 0.2));
  }
}

// Mean Q_safe over upright (or tipping) states with the action a, and the mean action gradient of P there.
struct ToyProbe {
  float q;
  Eigen::Vector2f gradient;
};

ToyProbe Probe(SafetyCritic& critic, bool tipping, float a0, float a1) {
  constexpr int kN = 64;
  Rng rng(99, "probe");
  Eigen::MatrixXf obs(3, kN), actions(2, kN);
  for (int j = 0; j < kN; ++j) {
    obs.col(j) << (tipping ? 1.0f : 0.0f), static_cast<float>(rng.Uniform(-1, 1)),
        static_cast<float>(rng.Uniform(-1, 1));
    actions.col(j) << a0, a1;
  }
  const SafetyPenalty penalty(&critic, 1.0f);
  Eigen::RowVectorXf p;
  Eigen::MatrixXf g;
  penalty.Evaluate(obs, actions, p, g);
  return {p.mean(), g.rowwise().mean()};
}

TEST(SafetyCriticTest, LearnsWhichActionsLeadToFallsAndPenaltyPushesThemBack) {
  SafetySettings settings;
  settings.hidden = {64, 64};
  settings.lr = 1e-3;
  // Each target sweep contracts the error of a bootstrapped value by γ = 0.9, and the target follows in about
  // 1/τ steps: τ = 0.02 lets 3000 steps converge (the default 0.005 would need four times as many).
  settings.tau = 0.02;
  SafetyCritic critic(3, 2, settings, 4);
  Rng rng(5, "toy");
  TransitionBatch b;
  Eigen::MatrixXf next_action;
  float loss = 0;
  for (int step = 0; step < 3000; ++step) {
    ToyBatch(128, rng, b, next_action);
    loss = critic.Update(b.observation, b.action, b.mask, b.next_observation, next_action);
  }
  EXPECT_TRUE(std::isfinite(loss));
  const ToyProbe falls = Probe(critic, false, 0.9f, 0.0f);
  const ToyProbe tips = Probe(critic, false, 0.0f, 0.9f);
  const ToyProbe safe = Probe(critic, false, 0.0f, 0.0f);
  const ToyProbe safe_negative = Probe(critic, false, -0.6f, -0.6f);
  const ToyProbe tipping = Probe(critic, true, 0.0f, 0.0f);
  EXPECT_GT(falls.q, 0.85f);
  EXPECT_GT(tips.q, 0.8f);  // γ_safe · 1 = 0.9 in the limit: the delayed fall is credited, discounted
  EXPECT_LT(tips.q, 0.98f);
  EXPECT_LT(safe.q, 0.05f);
  EXPECT_LT(safe_negative.q, 0.05f);
  EXPECT_GT(tipping.q, 0.85f);
  // Around the boundary a[0] = 0.5 the penalty's gradient points to larger a[0], so the actor's descent on
  // its loss moves a[0] down, and a step along −gradient lowers the predicted fall probability.
  for (const float a0 : {0.45f, 0.5f, 0.55f}) {
    const ToyProbe at = Probe(critic, false, a0, 0.0f);
    EXPECT_GT(at.gradient(0), 0.0f) << "a0 = " << a0;
    EXPECT_GT(at.gradient(0), 3.0f * std::abs(at.gradient(1))) << "a0 = " << a0;
    const float step = 0.1f / at.gradient.norm();
    EXPECT_LT(Probe(critic, false, a0 - step * at.gradient(0), -step * at.gradient(1)).q, at.q);
  }
}

ActorSpec ActorSettings() { return ActorSpec{.hidden = {8, 8}}; }

TEST(SafetyCriticTest, UpdateFromAgentBatchTrainsOnTheLastSlices) {
  SafetySettings settings = SmallSettings();
  settings.updates_per_step = 2;
  Actor actor(kObs, kAct, ActorSettings());
  Rng init(3, "actor");
  actor.Reinitialize(init);
  const TransitionBatch b = RandomBatch(3 * kBatch, 41);
  SafetyCritic fused(kObs, kAct, settings, 6), manual(kObs, kAct, settings, 6);
  const float loss = fused.UpdateFromAgentBatch(b, kBatch, actor);
  float expected = 0;
  for (int k = 1; k < 3; ++k) {
    const auto next_obs = b.next_observation.middleCols(k * kBatch, kBatch);
    const Eigen::MatrixXf& next_action = manual.SampleNextActions(actor, next_obs);
    expected +=
        manual.Update(b.observation.middleCols(k * kBatch, kBatch), b.action.middleCols(k * kBatch, kBatch),
                      b.mask.segment(k * kBatch, kBatch), next_obs, next_action);
  }
  EXPECT_FLOAT_EQ(loss, expected / 2);
  for (size_t i = 0; i < fused.network().parameters().size(); ++i) {
    EXPECT_EQ(fused.network().parameters()[i]->value, manual.network().parameters()[i]->value);
  }
  EXPECT_EQ(fused.optimizer().steps(), 2);
  settings.updates_per_step = 4;
  SafetyCritic too_many(kObs, kAct, settings, 6);
  EXPECT_THROW(too_many.UpdateFromAgentBatch(b, kBatch, actor), std::invalid_argument);
}

TEST(SafetyCriticTest, ReinitializeStartsFromUninformedPredictions) {
  SafetyCritic critic(kObs, kAct, SmallSettings(), 7);
  const TransitionBatch b = RandomBatch(kBatch, 51);
  for (int i = 0; i < 20; ++i) critic.Update(b.observation, b.action, b.mask, b.next_observation, b.action);
  critic.Reinitialize();
  Eigen::RowVectorXf q;
  critic.Predict(RandomMatrix(kObs, 32, 52, 3.0f), RandomMatrix(kAct, 32, 53), q);
  EXPECT_LT((q.array() - 0.5f).abs().maxCoeff(), 0.05f);
  EXPECT_EQ(critic.optimizer().steps(), 0);
  for (size_t i = 0; i < critic.network().parameters().size(); ++i) {
    EXPECT_EQ(critic.network().parameters()[i]->value, critic.target().parameters()[i]->value);
  }
}

TEST(SafetyCriticTest, SaveLoadRoundTripIsExact) {
  Actor actor(kObs, kAct, ActorSettings());
  Rng init(3, "actor");
  actor.Reinitialize(init);
  SafetyCritic saved(kObs, kAct, SmallSettings(), 8), loaded(kObs, kAct, SmallSettings(), 9);
  const TransitionBatch b = RandomBatch(kBatch, 61);
  for (int i = 0; i < 5; ++i) saved.UpdateFromAgentBatch(b, kBatch, actor);
  const auto path = std::filesystem::path(::testing::TempDir()) / "safety_critic.safetensors";
  SaveSafetyCriticState(saved, path);
  LoadSafetyCritic(loaded, path);
  auto expect_same = [&] {
    for (size_t i = 0; i < saved.network().parameters().size(); ++i) {
      EXPECT_EQ(saved.network().parameters()[i]->value, loaded.network().parameters()[i]->value);
      EXPECT_EQ(saved.target().parameters()[i]->value, loaded.target().parameters()[i]->value);
      EXPECT_EQ(saved.optimizer().first_moments()[i], loaded.optimizer().first_moments()[i]);
      EXPECT_EQ(saved.optimizer().second_moments()[i], loaded.optimizer().second_moments()[i]);
    }
    EXPECT_EQ(saved.optimizer().steps(), loaded.optimizer().steps());
    EXPECT_EQ(saved.init_rng().state(), loaded.init_rng().state());
    EXPECT_EQ(saved.next_action_rng().state(), loaded.next_action_rng().state());
  };
  expect_same();
  // Training continues bit for bit, next-action noise included.
  EXPECT_EQ(saved.UpdateFromAgentBatch(b, kBatch, actor), loaded.UpdateFromAgentBatch(b, kBatch, actor));
  expect_same();

  // A weights-only file sets both networks and leaves the optimizer and generators alone.
  TensorMap tensors;
  std::map<std::string, std::string> metadata;
  AddSafetyCriticTensors(saved, /*training_state=*/false, tensors, metadata);
  const auto weights_path = std::filesystem::path(::testing::TempDir()) / "safety_critic_weights.safetensors";
  SaveSafetensors(weights_path, tensors, metadata);
  SafetyCritic fresh(kObs, kAct, SmallSettings(), 10);
  const Rng::State fresh_rng = fresh.next_action_rng().state();
  LoadSafetyCritic(fresh, weights_path);
  for (size_t i = 0; i < saved.network().parameters().size(); ++i) {
    EXPECT_EQ(saved.network().parameters()[i]->value, fresh.network().parameters()[i]->value);
    EXPECT_EQ(saved.target().parameters()[i]->value, fresh.target().parameters()[i]->value);
  }
  EXPECT_EQ(fresh.optimizer().steps(), 0);
  EXPECT_EQ(fresh.next_action_rng().state(), fresh_rng);

  SafetySettings other = SmallSettings();
  other.hidden = {10, 10};
  SafetyCritic wrong(kObs, kAct, other, 9);
  EXPECT_THROW(LoadSafetyCritic(wrong, path), InputError);
}

}  // namespace
}  // namespace aprl
