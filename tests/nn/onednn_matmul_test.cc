#include "aprl/nn/onednn_matmul.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <bit>
#include <cstdint>

#include "aprl/core/error.h"
#include "aprl/core/random.h"
#include "aprl/nn/init.h"
#include "aprl/nn/linear.h"
#include "aprl/nn/matmul_kernel.h"
#include "aprl/nn/mlp.h"
#include "testing/gradient_check.h"

namespace aprl {
namespace {

using testing::RandomMatrix;

#define SKIP_WITHOUT_ONEDNN() \
  if (!MatmulKernelAvailable(MatmulKernel::kOneDnn)) GTEST_SKIP() << "this build has no oneDNN"
#define SKIP_WITHOUT_BF16() \
  if (!MatmulKernelAvailable(MatmulKernel::kOneDnnBf16)) GTEST_SKIP() << "no oneDNN, or no AVX512_BF16 here"

double RelativeError(const Eigen::MatrixXf& c, const Eigen::MatrixXf& reference) {
  return (c - reference).norm() / reference.norm();
}

// The value BF16 keeps of x: its 8 significant bits, rounded to nearest even.
float RoundToBf16(float x) {
  const uint32_t bits = std::bit_cast<uint32_t>(x);
  return std::bit_cast<float>(((bits + 0x7fffu + ((bits >> 16) & 1u)) >> 16) << 16);
}

// Operands taken as blocks of larger matrices, so that their leading dimension is not their row count.
struct Case {
  bool trans_a, trans_b;
  bool bias;
};

class OneDnnProductTest : public ::testing::TestWithParam<Case> {};

TEST_P(OneDnnProductTest, MatchesEigenInFp32AndBf16) {
  SKIP_WITHOUT_ONEDNN();
  const Case c = GetParam();
  const int m = 37, n = 19, k = 23;
  const Eigen::MatrixXf a_store = RandomMatrix(c.trans_a ? k + 3 : m + 3, c.trans_a ? m : k, 1);
  const Eigen::MatrixXf b_store = RandomMatrix(c.trans_b ? n + 5 : k + 5, c.trans_b ? k : n, 2);
  const auto a = a_store.topRows(a_store.rows() - 3);
  const auto b = b_store.topRows(b_store.rows() - 5);
  const Eigen::VectorXf bias = RandomMatrix(m, 1, 3);
  auto reference = [&](const Eigen::MatrixXf& a_used, const Eigen::MatrixXf& b_used) {
    Eigen::MatrixXf product = (c.trans_a ? Eigen::MatrixXf(a_used.transpose()) : a_used) *
                              (c.trans_b ? Eigen::MatrixXf(b_used.transpose()) : b_used);
    if (c.bias) product.colwise() += bias;
    return product;
  };
  Eigen::MatrixXf fp32, bf16;
  OneDnnMultiply(a, c.trans_a, b, c.trans_b, c.bias ? bias.data() : nullptr, false, fp32);
  ASSERT_EQ(fp32.rows(), m);
  ASSERT_EQ(fp32.cols(), n);
  EXPECT_LT(RelativeError(fp32, reference(a, b)), 1e-6);
  SKIP_WITHOUT_BF16();
  OneDnnMultiply(a, c.trans_a, b, c.trans_b, c.bias ? bias.data() : nullptr, true, bf16);
  // BF16: the product of the rounded operands, accumulated in FP32; about 3e-3 from the FP32 product.
  const Eigen::MatrixXf a16 = a.unaryExpr(&RoundToBf16), b16 = b.unaryExpr(&RoundToBf16);
  EXPECT_LT(RelativeError(bf16, reference(a16, b16)), 1e-6);
  const double bf16_error = RelativeError(bf16, reference(a, b));
  EXPECT_GT(bf16_error, 1e-4);
  EXPECT_LT(bf16_error, 1e-2);
}

INSTANTIATE_TEST_SUITE_P(Transpositions, OneDnnProductTest,
                         ::testing::Values(Case{false, false, true}, Case{false, true, false},
                                           Case{true, false, false}, Case{true, true, true}));

// The same product gives the same bits on every thread and for any learner thread count.
TEST(OneDnnMultiplyTest, SameBitsOnEveryThread) {
  SKIP_WITHOUT_ONEDNN();
  const Eigen::MatrixXf a = RandomMatrix(256, 256, 4), b = RandomMatrix(256, 256, 5);
  Eigen::MatrixXf alone;
  OneDnnMultiply(a, false, b, true, nullptr, false, alone);
  Eigen::MatrixXf on_thread[2];
#pragma omp parallel for num_threads(2)
  for (int t = 0; t < 2; ++t) OneDnnMultiply(a, false, b, true, nullptr, false, on_thread[t]);
  for (const Eigen::MatrixXf& c : on_thread) EXPECT_TRUE(c == alone);
}

// The products leave the calling thread's OpenMP thread count as they found it.
TEST(OneDnnMultiplyTest, KeepsTheThreadCount) {
  SKIP_WITHOUT_ONEDNN();
  const int before = omp_get_max_threads();
  omp_set_num_threads(3);
  Eigen::MatrixXf c;
  OneDnnMultiply(RandomMatrix(8, 4, 6), false, RandomMatrix(4, 2, 7), false, nullptr, false, c);
  EXPECT_EQ(omp_get_max_threads(), 3);
  omp_set_num_threads(before);
}

TEST(OneDnnMultiplyTest, RefusesOperandsThatDoNotFit) {
  SKIP_WITHOUT_ONEDNN();
  Eigen::MatrixXf c;
  EXPECT_THROW(OneDnnMultiply(RandomMatrix(3, 4, 1), false, RandomMatrix(5, 2, 2), false, nullptr, false, c),
               std::invalid_argument);
}

// A Linear layer gives Eigen's results on oneDNN, its gradients included (the row band too).
TEST(OneDnnLinearTest, MatchesTheEigenLayer) {
  SKIP_WITHOUT_ONEDNN();
  Linear eigen(10, 6, "l"), onednn(10, 6, "l", MatmulKernel::kOneDnn);
  Rng rng(8);
  InitOrthogonal(eigen.weight.value, 1.0f, rng);
  eigen.bias.value = RandomMatrix(6, 1, 9);
  onednn.weight.value = eigen.weight.value;
  onednn.bias.value = eigen.bias.value;
  const Eigen::MatrixXf x = RandomMatrix(10, 7, 10), dy = RandomMatrix(6, 7, 11);
  Eigen::MatrixXf y_eigen, y_onednn, dx_eigen, dx_onednn;
  eigen.Forward(x, y_eigen);
  onednn.Forward(x, y_onednn);
  EXPECT_LT(RelativeError(y_onednn, y_eigen), 1e-6);
  eigen.ParameterGradients(x, dy);
  onednn.ParameterGradients(x, dy);
  EXPECT_LT(RelativeError(onednn.weight.grad, eigen.weight.grad), 1e-6);
  EXPECT_TRUE(onednn.bias.grad == eigen.bias.grad);
  eigen.InputGradient(dy, dx_eigen, 7, 3);
  onednn.InputGradient(dy, dx_onednn, 7, 3);
  ASSERT_EQ(dx_onednn.rows(), 3);
  EXPECT_LT(RelativeError(dx_onednn, dx_eigen), 1e-6);
}

// The tolerance of the BF16 kernel, stated: a DroQ critic (73 → 256 → 256 → 1, LayerNorm, batch 256) with
// BF16 products gives Q-values within 1 % (relative, Frobenius) of the FP32 one with the same weights, whose
// products match Eigen's (above) and so PyTorch's. The parameter gradients, through the ReLUs whose sign the
// rounding flips near 0 and LayerNorm's cancelling sums, differ more: within 10 %, still pointing the same
// way (cosine above 0.995), which Adam's minibatch noise dwarfs.
TEST(OneDnnLinearTest, Bf16CriticStaysCloseToFp32) {
  SKIP_WITHOUT_BF16();
  MlpSpec spec{.inputs = 73, .hidden = {256, 256}, .outputs = 1, .layer_norm = true};
  Mlp fp32(spec, "critic");
  spec.matmul = MatmulKernel::kOneDnnBf16;
  Mlp bf16(spec, "critic");
  Rng rng(12);
  fp32.InitOrthogonal(1.0f, rng);
  for (size_t i = 0; i < fp32.parameters().size(); ++i)
    bf16.parameters()[i]->value = fp32.parameters()[i]->value;
  const Eigen::MatrixXf x = RandomMatrix(73, 256, 13), d_output = RandomMatrix(1, 256, 14);
  MlpWorkspace ws32, ws16;
  fp32.Forward(x, ws32, nullptr);
  bf16.Forward(x, ws16, nullptr);
  const double q_error = RelativeError(ws16.output, ws32.output);
  EXPECT_GT(q_error, 1e-5);  // the products did run in BF16
  EXPECT_LT(q_error, 1e-2);
  fp32.Backward(x, d_output, ws32, true);
  bf16.Backward(x, d_output, ws16, true);
  for (size_t i = 0; i < fp32.parameters().size(); ++i) {
    const Eigen::MatrixXf &g16 = bf16.parameters()[i]->grad, &g32 = fp32.parameters()[i]->grad;
    const double cosine = (g16.array() * g32.array()).sum() / (g16.norm() * g32.norm());
    EXPECT_LT(RelativeError(g16, g32), 0.1) << fp32.parameters()[i]->name;
    EXPECT_GT(cosine, 0.995) << fp32.parameters()[i]->name;
  }
}

TEST(MatmulKernelTest, NamesAndRefusals) {
  EXPECT_EQ(ParseMatmulKernel("eigen", "agent.matmul"), MatmulKernel::kEigen);
  EXPECT_EQ(Fp32Of(MatmulKernel::kOneDnnBf16), MatmulKernel::kOneDnn);
  EXPECT_EQ(Fp32Of(MatmulKernel::kEigen), MatmulKernel::kEigen);
  try {
    ParseMatmulKernel("mkl", "agent.matmul");
    FAIL() << "an unknown kernel was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("agent.matmul = \"mkl\""), std::string::npos) << e.what();
  }
  if (MatmulKernelAvailable(MatmulKernel::kOneDnnBf16)) {
    EXPECT_EQ(ParseMatmulKernel("onednn_bf16", "agent.matmul"), MatmulKernel::kOneDnnBf16);
  } else {
    EXPECT_THROW(ParseMatmulKernel("onednn_bf16", "agent.matmul"), InputError);
  }
  if (!MatmulKernelAvailable(MatmulKernel::kOneDnn)) {
    EXPECT_THROW(ParseMatmulKernel("onednn", "agent.matmul"), InputError);
  }
}

}  // namespace
}  // namespace aprl
