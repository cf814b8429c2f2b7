#include "aprl/limits/dynamics_surprise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "aprl/core/error.h"

namespace aprl {
namespace {

constexpr int kObs = 5;
constexpr int kAct = 2;

class DynamicsSurpriseTest : public ::testing::Test {
 protected:
  DynamicsSurpriseTest() : model_(kObs, kAct, SmallAgent()) {
    Rng rng(1, "init");
    model_.Reinitialize(rng);
  }
  static AgentSettings SmallAgent() {
    AgentSettings s;
    s.dynamics_hidden = {16, 16};
    return s;
  }
  // A deterministic transition t, with dimensions of very different spreads (dimension 4 never moves).
  static void Transition(int t, Eigen::VectorXf& s, Eigen::VectorXf& a, Eigen::VectorXf& next) {
    s.resize(kObs);
    next.resize(kObs);
    a.resize(kAct);
    for (int d = 0; d < kObs; ++d) {
      const float spread = d == 4 ? 0.0f : std::pow(10.0f, static_cast<float>(d - 1));
      s[d] = spread * std::sin(0.7f * t + d);
      next[d] = spread * std::sin(0.7f * (t + 1) + d) + (d == 4 ? 0.25f : 0.0f);
    }
    a << std::cos(0.3f * t), -0.5f;
  }
  // The raw residuals ŝ' − s' of one transition.
  Eigen::VectorXf Residual(const Eigen::VectorXf& s, const Eigen::VectorXf& a, const Eigen::VectorXf& next) {
    DynamicsWorkspace ws;
    model_.PredictionResiduals(s, a, next, ws);
    return ws.residual.col(0);
  }

  DynamicsModel model_;
};

TEST_F(DynamicsSurpriseTest, WithoutNormalisationItIsTheModelsMeanSquaredError) {
  LimitsSettings settings;
  settings.error_normalization = "none";
  DynamicsSurprise surprise(settings, kObs);
  Eigen::VectorXf s, a, next;
  for (int t = 0; t < 5; ++t) {
    Transition(t, s, a, next);
    Eigen::RowVectorXf errors;
    model_.PredictionErrors(s, a, next, errors);
    EXPECT_NEAR(surprise.NewestError(model_, s, a, next), errors[0], 1e-5 * errors[0]) << t;
  }
  EXPECT_EQ(surprise.scale(), Eigen::VectorXf::Ones(kObs));
}

TEST_F(DynamicsSurpriseTest, ObservationStdNormalisationArithmetic) {
  LimitsSettings settings;
  settings.error_normalization = "observation_std";
  DynamicsSurprise surprise(settings, kObs);
  Eigen::VectorXf s, a, next;
  std::vector<Eigen::VectorXd> shown;
  for (int t = 0; t < 30; ++t) {
    Transition(t, s, a, next);
    // The scale of the observations shown before this transition, computed here the plain way.
    Eigen::VectorXd scale = Eigen::VectorXd::Ones(kObs);
    if (shown.size() >= 2) {
      Eigen::VectorXd mean = Eigen::VectorXd::Zero(kObs), var = Eigen::VectorXd::Zero(kObs);
      for (const auto& x : shown) mean += x;
      mean /= static_cast<double>(shown.size());
      for (const auto& x : shown) var += (x - mean).cwiseAbs2();
      const Eigen::VectorXd std = (var / static_cast<double>(shown.size())).cwiseSqrt();
      scale = std.cwiseMax(kRelativeStdFloor * std.maxCoeff());
    }
    const Eigen::VectorXd r = Residual(s, a, next).cast<double>();
    const double expected = r.cwiseQuotient(scale).squaredNorm() / kObs;
    EXPECT_NEAR(surprise.NewestError(model_, s, a, next), expected, 1e-4 * expected) << t;
    shown.push_back(next.cast<double>());
  }
  // The constant dimension sits on the floor: 1e-3 of the widest spread (dimension 3, spread 100).
  const double widest = surprise.scale().maxCoeff();
  EXPECT_GT(widest, 50.0);
  EXPECT_NEAR(surprise.scale()[4], 1e-3 * widest, 1e-6 * widest);
  EXPECT_EQ(surprise.observation_count(), 30);
}

TEST_F(DynamicsSurpriseTest, RecentErrorAveragesTheLatestTransitions) {
  ReplayBuffer buffer(1000, kObs, kAct, 0);
  DynamicsSurprise surprise(LimitsSettings{}, kObs);
  EXPECT_EQ(surprise.RecentError(model_, buffer), 0.0);
  Eigen::VectorXf s, a, next;
  auto mean_of_last = [&](int first, int last) {
    double sum = 0;
    for (int t = first; t < last; ++t) {
      Transition(t, s, a, next);
      sum += Residual(s, a, next).squaredNorm() / kObs;
    }
    return sum / (last - first);
  };
  for (int t = 0; t < 10; ++t) {
    Transition(t, s, a, next);
    buffer.Insert(s.data(), a.data(), 0.0f, 1.0f, next.data());
  }
  // Fewer than 256: all of them (not the released code's wrap-around into empty slots).
  const double ten = mean_of_last(0, 10);
  EXPECT_NEAR(surprise.RecentError(model_, buffer), ten, 1e-5 * ten);
  for (int t = 10; t < 300; ++t) {
    Transition(t, s, a, next);
    buffer.Insert(s.data(), a.data(), 0.0f, 1.0f, next.data());
  }
  const double latest = mean_of_last(300 - kRecentTransitions, 300);
  EXPECT_NEAR(surprise.RecentError(model_, buffer), latest, 1e-5 * latest);
  EXPECT_EQ(surprise.observation_count(), 0);  // the buffer's transitions were already shown
}

TEST_F(DynamicsSurpriseTest, SaveAndRestoreContinueIdentically) {
  LimitsSettings settings;
  settings.error_normalization = "observation_std";
  DynamicsSurprise a(settings, kObs);
  Eigen::VectorXf s, act, next;
  for (int t = 0; t < 12; ++t) {
    Transition(t, s, act, next);
    a.NewestError(model_, s, act, next);
  }
  DynamicsSurprise b(settings, kObs);
  b.RestoreState(a.SaveState());
  EXPECT_EQ(b.scale(), a.scale());
  for (int t = 12; t < 20; ++t) {
    Transition(t, s, act, next);
    EXPECT_EQ(a.NewestError(model_, s, act, next), b.NewestError(model_, s, act, next)) << t;
  }
  std::vector<double> state = a.SaveState();
  EXPECT_EQ(state[0], 1.0);
  DynamicsSurprise other(settings, kObs + 1);
  EXPECT_THROW(other.RestoreState(state), InputError);
  state[0] = 2;
  EXPECT_THROW(b.RestoreState(state), InputError);
}

TEST(DynamicsSurpriseSettingsTest, RejectsUnknownNormalisation) {
  LimitsSettings settings;
  settings.error_normalization = "zscore";
  EXPECT_THROW(DynamicsSurprise(settings, 5), std::invalid_argument);
}

}  // namespace
}  // namespace aprl
