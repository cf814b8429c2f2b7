#include "aprl/nn/mlp.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "testing/gradient_check.h"

namespace aprl {
namespace {

using testing::RandomMatrix;

// A loss Σ c ⊙ f(x) whose dropout masks are the same at every evaluation (the generator is restored).
struct Fixture {
  explicit Fixture(const MlpSpec& spec) : net(spec, "net") {
    Rng init(1);
    net.InitOrthogonal(1.2f, init);
    // Non-trivial LayerNorm parameters so their gradients are exercised.
    for (Parameter* p : net.parameters()) {
      if (p->name.find("norm") != std::string::npos) p->value += RandomMatrix(p->value.rows(), 1, 7, 0.3f);
    }
    x = RandomMatrix(spec.inputs, 6, 2);
    c = RandomMatrix(spec.outputs, 6, 3);
  }
  double Loss(NormMode mode = NormMode::kEval) {
    Rng rng = dropout_rng;
    net.Forward(x, ws, &rng, mode);
    return (c.array() * ws.output.array()).sum();
  }
  Mlp net;
  MlpWorkspace ws;
  Rng dropout_rng{5};
  Eigen::MatrixXf x, c;
};

TEST(MlpTest, PlainReluNetworkGradients) {
  Fixture f(MlpSpec{.inputs = 5, .hidden = {8, 7}, .outputs = 3});
  f.Loss();
  f.net.Backward(f.x, f.c, f.ws, true, 0, 5);
  const Eigen::MatrixXf dx = f.ws.input_grad;
  testing::ExpectParameterGradientsMatch(f.net.parameters(), [&] { return f.Loss(); });
  testing::ExpectGradientMatches(
      f.x, dx, [&] { return f.Loss(); }, "input");
}

TEST(MlpTest, DropoutLayerNormNetworkGradients) {
  Fixture f(MlpSpec{.inputs = 6, .hidden = {9, 8}, .outputs = 2, .dropout = 0.2f, .layer_norm = true});
  f.Loss();
  f.net.Backward(f.x, f.c, f.ws, true, 4, 2);  // input gradient of the last two rows only
  const Eigen::MatrixXf dx = f.ws.input_grad;
  ASSERT_EQ(dx.rows(), 2);
  testing::ExpectParameterGradientsMatch(f.net.parameters(), [&] { return f.Loss(); });
  Eigen::MatrixXf band = f.x.bottomRows(2);
  testing::ExpectGradientMatches(
      band, dx,
      [&] {
        f.x.bottomRows(2) = band;
        return f.Loss();
      },
      "input rows");
}

// CrossQ's networks: BatchRenorm on the input and after each hidden ReLU, in the warm-up (plain batch
// normalisation) so that the batch statistics are all there is to differentiate through.
MlpSpec RenormSpec() { return MlpSpec{.inputs = 5, .hidden = {8, 7}, .outputs = 3, .batch_renorm = true}; }

TEST(MlpTest, BatchRenormNetworkGradientsInTrainingMode) {
  Fixture f(RenormSpec());
  f.Loss(NormMode::kTraining);
  f.net.Backward(f.x, f.c, f.ws, true, 1, 3);
  const Eigen::MatrixXf dx = f.ws.input_grad;
  ASSERT_EQ(dx.rows(), 3);
  const auto loss = [&] { return f.Loss(NormMode::kTraining); };
  testing::ExpectParameterGradientsMatch(f.net.parameters(), loss);
  Eigen::MatrixXf band = f.x.middleRows(1, 3);
  testing::ExpectGradientMatches(
      band, dx,
      [&] {
        f.x.middleRows(1, 3) = band;
        return loss();
      },
      "input rows");
}

TEST(MlpTest, BatchRenormNetworkInputGradientInEvalMode) {
  Fixture f(RenormSpec());
  // Running statistics away from their initial 0 and 1, from two training passes.
  for (int i = 0; i < 2; ++i) {
    f.Loss(NormMode::kTraining);
    f.net.UpdateStatistics(f.ws);
  }
  EXPECT_EQ(f.net.renorms()[1].steps(), 2);
  EXPECT_FALSE(f.net.statistics()[0]->value.isZero());
  f.Loss(NormMode::kEval);
  f.net.Backward(f.x, f.c, f.ws, false, 0, 5);
  const Eigen::MatrixXf dx = f.ws.input_grad;
  testing::ExpectGradientMatches(
      f.x, dx, [&] { return f.Loss(NormMode::kEval); }, "input");
  // Parameter gradients are a training-mode matter, and so are statistics updates.
  EXPECT_THROW(f.net.Backward(f.x, f.c, f.ws, true), std::logic_error);
  EXPECT_THROW(f.net.UpdateStatistics(f.ws), std::logic_error);
}

TEST(MlpTest, BatchRenormNamesFollowTheComputation) {
  Mlp net(MlpSpec{.inputs = 3, .hidden = {4}, .outputs = 2, .batch_renorm = true}, "actor");
  std::vector<std::string> names, statistics;
  for (const Parameter* p : net.parameters()) names.push_back(p->name);
  for (const Parameter* p : net.statistics()) statistics.push_back(p->name);
  EXPECT_EQ(names, (std::vector<std::string>{"actor.input_renorm.weight", "actor.input_renorm.bias",
                                             "actor.0.weight", "actor.0.bias", "actor.0.renorm.weight",
                                             "actor.0.renorm.bias", "actor.1.weight", "actor.1.bias"}));
  EXPECT_EQ(statistics,
            (std::vector<std::string>{"actor.input_renorm.running_mean", "actor.input_renorm.running_var",
                                      "actor.0.renorm.running_mean", "actor.0.renorm.running_var"}));
}

TEST(MlpTest, ParametersInFixedOrderWithNames) {
  Mlp net(MlpSpec{.inputs = 3, .hidden = {4}, .outputs = 2, .layer_norm = true}, "critic0");
  std::vector<std::string> names;
  for (const Parameter* p : net.parameters()) names.push_back(p->name);
  EXPECT_EQ(names, (std::vector<std::string>{"critic0.0.weight", "critic0.0.bias", "critic0.0.norm.scale",
                                             "critic0.0.norm.bias", "critic0.1.weight", "critic0.1.bias"}));
  EXPECT_EQ(net.parameter_count(), 3 * 4 + 4 + 4 + 4 + 4 * 2 + 2);
}

TEST(MlpTest, BackwardWithoutParameterGradientsLeavesThemUntouched) {
  Fixture f(MlpSpec{.inputs = 4, .hidden = {5}, .outputs = 1});
  for (Parameter* p : f.net.parameters()) p->grad.setConstant(7.0f);
  f.Loss();
  f.net.Backward(f.x, f.c, f.ws, false, 0, 4);
  for (const Parameter* p : f.net.parameters()) EXPECT_TRUE((p->grad.array() == 7.0f).all());
}

}  // namespace
}  // namespace aprl
