#include "aprl/nn/mlp.h"

#include <gtest/gtest.h>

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
  double Loss() {
    Rng rng = dropout_rng;
    net.Forward(x, ws, &rng);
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
  testing::ExpectGradientMatches(f.x, dx, [&] { return f.Loss(); }, "input");
}

TEST(MlpTest, DropoutLayerNormNetworkGradients) {
  Fixture f(MlpSpec{.inputs = 6, .hidden = {9, 8}, .outputs = 2, .dropout = 0.2f, .layer_norm = true});
  f.Loss();
  f.net.Backward(f.x, f.c, f.ws, true, 4, 2);  // input gradient of the last two rows only
  const Eigen::MatrixXf dx = f.ws.input_grad;
  ASSERT_EQ(dx.rows(), 2);
  testing::ExpectParameterGradientsMatch(f.net.parameters(), [&] { return f.Loss(); });
  Eigen::MatrixXf band = f.x.bottomRows(2);
  testing::ExpectGradientMatches(band, dx, [&] {
    f.x.bottomRows(2) = band;
    return f.Loss();
  }, "input rows");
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
