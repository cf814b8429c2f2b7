#include "aprl/nn/batch_renorm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "testing/gradient_check.h"

namespace aprl {
namespace {

using testing::RandomMatrix;

constexpr double kEpsilon = 1e-3;  // the default BatchRenormSettings::epsilon

// A layer with a random scale and bias, so that no term of the gradient hides behind weight 1 and bias 0.
BatchRenorm RandomLayer(int features, const BatchRenormSettings& settings = {}) {
  BatchRenorm layer(features, "brn", settings);
  layer.weight.value = RandomMatrix(features, 1, 2).array() + 1.5f;
  layer.bias.value = RandomMatrix(features, 1, 3);
  return layer;
}

// The batch's mean and biased variance of every row, in double.
void RowStatistics(const Eigen::MatrixXf& x, Eigen::ArrayXd& mean, Eigen::ArrayXd& var) {
  const Eigen::ArrayXXd xd = x.cast<double>().array();
  mean = xd.rowwise().mean();
  var = (xd.colwise() - mean).square().rowwise().mean();
}

// weight * (r * (x - mu_B) / sigma_B + d) + bias per row, written out in double.
Eigen::MatrixXd Reference(const BatchRenorm& layer, const Eigen::MatrixXf& x, const Eigen::ArrayXd& r,
                          const Eigen::ArrayXd& d) {
  Eigen::ArrayXd mean, var;
  RowStatistics(x, mean, var);
  const Eigen::ArrayXd gamma = layer.weight.value.col(0).cast<double>().array();
  const Eigen::ArrayXd beta = layer.bias.value.col(0).cast<double>().array();
  const Eigen::ArrayXXd x_hat =
      (x.cast<double>().array().colwise() - mean).colwise() / (var + kEpsilon).sqrt();
  return (((x_hat.colwise() * r).colwise() + d).colwise() * gamma).colwise() + beta;
}

// sum(c .* y): its gradient with respect to y is c.
double WeightedSum(const Eigen::MatrixXf& c, const Eigen::MatrixXf& y) {
  return (c.cast<double>().array() * y.cast<double>().array()).sum();
}

// Running statistics that give r = sqrt((var_B + eps) / (var_scale var_B + eps)) and d = d_target for batch
// x: running_var = var_scale var_B, running_mean = mu_B - d_target sigma_r.
void SetRunningStatistics(BatchRenorm& layer, const Eigen::MatrixXf& x, const Eigen::ArrayXf& var_scale,
                          const Eigen::ArrayXf& d_target) {
  BatchRenormCache cache;
  Eigen::MatrixXf y;
  layer.ForwardTraining(x, cache, y);
  layer.running_var.value = (var_scale * cache.batch_var.array()).matrix();
  const Eigen::ArrayXf sigma_r = (layer.running_var.value.array() + 1e-3f).sqrt();
  layer.running_mean.value = (cache.batch_mean.array() - d_target * sigma_r).matrix();
}

// Checks Backward's weight, bias and input gradients against central differences of sum(c .* y).
// Backward treats r and d as constants, so its input gradient is that of weight * (r * x_hat + d) + bias with
// r and d held at the unperturbed batch's values. hold_r_and_d evaluates that function; without it the
// layer's own forward is differenced, which is the same function only where r and d cannot move (the warm-up,
// or both clipped), and the loss checks that they do not.
void ExpectGradientsMatch(BatchRenorm& layer, Eigen::MatrixXf x, bool hold_r_and_d) {
  const Eigen::MatrixXf c = RandomMatrix(static_cast<int>(x.rows()), static_cast<int>(x.cols()), 5);
  BatchRenormCache cache;
  Eigen::MatrixXf y, dx;
  layer.ForwardTraining(x, cache, y);
  const Eigen::VectorXf r = cache.r, d = cache.d;
  layer.Backward(cache, c, dx, true);

  auto live = [&] {
    BatchRenormCache k;
    Eigen::MatrixXf out;
    layer.ForwardTraining(x, k, out);
    EXPECT_EQ(k.r, r);
    EXPECT_EQ(k.d, d);
    return WeightedSum(c, out);
  };
  auto held = [&] {
    BatchRenormCache k;
    Eigen::MatrixXf out;
    layer.ForwardTraining(x, k, out);
    Eigen::MatrixXd held_y = k.x_hat.cast<double>();
    for (Eigen::Index i = 0; i < held_y.rows(); ++i) {
      held_y.row(i) = layer.weight.value(i) * (r[i] * held_y.row(i).array() + d[i]) + layer.bias.value(i);
    }
    return (c.cast<double>().array() * held_y.array()).sum();
  };
  EXPECT_NEAR(held(), live(), 1e-4 * std::abs(live()) + 1e-4);  // the same function at the unperturbed batch

  // r and d do not depend on weight and bias: the layer's own forward is the right function for those.
  testing::ExpectParameterGradientsMatch({&layer.weight, &layer.bias}, live);
  testing::ExpectGradientMatches(
      x, dx, hold_r_and_d ? std::function<double()>(held) : std::function<double()>(live), "input");
}

TEST(BatchRenormTest, GradientsMatchFiniteDifferencesDuringTheWarmUp) {
  BatchRenorm layer = RandomLayer(6);
  ASSERT_LT(layer.steps(), layer.settings().warmup_steps);
  ExpectGradientsMatch(layer, RandomMatrix(6, 8, 4, 2.0f), false);
}

TEST(BatchRenormTest, GradientsMatchFiniteDifferencesWithRAndDInsideTheirRanges) {
  BatchRenorm layer = RandomLayer(6);
  layer.set_steps(layer.settings().warmup_steps);
  const Eigen::MatrixXf x = RandomMatrix(6, 8, 4, 2.0f);
  Eigen::ArrayXf var_scale(6), d_target(6);
  var_scale << 0.5f, 2.0f, 0.3f, 4.0f, 0.6f, 1.5f;
  d_target << -1.5f, 1.0f, 2.0f, -0.5f, 0.7f, -2.5f;
  SetRunningStatistics(layer, x, var_scale, d_target);
  BatchRenormCache cache;
  Eigen::MatrixXf y;
  layer.ForwardTraining(x, cache, y);
  for (int i = 0; i < 6; ++i) {
    EXPECT_GT(std::abs(cache.r[i] - 1.0f), 0.1f) << i;
    EXPECT_GT(cache.r[i], 1.0f / 3.0f + 0.05f) << i;
    EXPECT_LT(cache.r[i], 3.0f - 0.05f) << i;
    EXPECT_NEAR(cache.d[i], d_target[i], 1e-5f) << i;
  }
  ExpectGradientsMatch(layer, x, true);

  // The stop-gradient matters here: differencing the layer's own forward, where r and d follow the batch,
  // gives a different input gradient.
  Eigen::MatrixXf dx, perturbed = x;
  layer.Backward(cache, Eigen::MatrixXf::Ones(6, 8), dx, false);
  const float h = 1e-3f;
  double largest_difference = 0;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    perturbed.data()[k] = x.data()[k] + h;
    layer.ForwardTraining(perturbed, cache, y);
    const double up = y.cast<double>().sum();
    perturbed.data()[k] = x.data()[k] - h;
    layer.ForwardTraining(perturbed, cache, y);
    const double down = y.cast<double>().sum();
    perturbed.data()[k] = x.data()[k];
    largest_difference = std::max(largest_difference, std::abs((up - down) / (2 * h) - dx.data()[k]));
  }
  EXPECT_GT(largest_difference, 0.5);
}

TEST(BatchRenormTest, GradientsMatchFiniteDifferencesWithRAndDClipped) {
  BatchRenorm layer = RandomLayer(6);
  layer.set_steps(layer.settings().warmup_steps + 7);
  const Eigen::MatrixXf x = RandomMatrix(6, 8, 4, 2.0f);
  Eigen::ArrayXf var_scale(6), d_target(6);
  var_scale << 1.0f / 16, 16.0f, 1.0f / 25, 20.0f, 1.0f / 16, 16.0f;
  d_target << 8.0f, -8.0f, -9.0f, 9.0f, 10.0f, -10.0f;
  SetRunningStatistics(layer, x, var_scale, d_target);
  BatchRenormCache cache;
  Eigen::MatrixXf y;
  layer.ForwardTraining(x, cache, y);
  for (int i = 0; i < 6; ++i) {
    EXPECT_FLOAT_EQ(cache.r[i], var_scale[i] < 1.0f ? 3.0f : 1.0f / 3.0f) << i;
    EXPECT_FLOAT_EQ(cache.d[i], d_target[i] > 0.0f ? 5.0f : -5.0f) << i;
  }
  ExpectGradientsMatch(layer, x, false);
}

TEST(BatchRenormTest, RunningStatisticsFollowTheBatchesWithMomentum) {
  BatchRenorm layer(2, "brn");
  Eigen::MatrixXf first(2, 4), second(2, 4);
  first << 1, 2, 3, 6,     // mean 3, biased variance (4 + 1 + 0 + 9) / 4 = 3.5
      0, -2, 2, 4;         // mean 1, variance (1 + 9 + 1 + 9) / 4 = 5
  second << -1, -1, 1, 5,  // mean 1, variance (4 + 4 + 0 + 16) / 4 = 6
      10, 10, 10, 10;      // mean 10, variance 0
  BatchRenormCache cache;
  Eigen::MatrixXf y;

  layer.ForwardTraining(first, cache, y);
  EXPECT_NEAR(cache.batch_mean[0], 3.0f, 1e-6f);
  EXPECT_NEAR(cache.batch_mean[1], 1.0f, 1e-6f);
  EXPECT_NEAR(cache.batch_var[0], 3.5f, 1e-6f);  // not the unbiased 14 / 3
  EXPECT_NEAR(cache.batch_var[1], 5.0f, 1e-6f);
  EXPECT_EQ(layer.steps(), 0);
  layer.UpdateStatistics(cache);
  EXPECT_EQ(layer.steps(), 1);
  // 0.99 * 0 + 0.01 * 3, 0.99 * 0 + 0.01 * 1; 0.99 * 1 + 0.01 * 3.5, 0.99 * 1 + 0.01 * 5.
  EXPECT_NEAR(layer.running_mean.value(0), 0.03f, 1e-6f);
  EXPECT_NEAR(layer.running_mean.value(1), 0.01f, 1e-6f);
  EXPECT_NEAR(layer.running_var.value(0), 1.025f, 1e-6f);
  EXPECT_NEAR(layer.running_var.value(1), 1.04f, 1e-6f);

  layer.ForwardTraining(second, cache, y);
  EXPECT_NEAR(cache.batch_mean[0], 1.0f, 1e-6f);
  EXPECT_NEAR(cache.batch_mean[1], 10.0f, 1e-6f);
  EXPECT_NEAR(cache.batch_var[0], 6.0f, 1e-6f);
  EXPECT_EQ(cache.batch_var[1], 0.0f);
  EXPECT_NEAR(cache.inv_std[1], 1.0f / std::sqrt(1e-3f), 1e-3f);  // epsilon keeps a constant row finite
  EXPECT_TRUE(y.row(1).isZero());                                 // x_hat 0, bias 0
  layer.UpdateStatistics(cache);
  EXPECT_EQ(layer.steps(), 2);
  // 0.99 * 0.03 + 0.01 * 1, 0.99 * 0.01 + 0.01 * 10; 0.99 * 1.025 + 0.01 * 6, 0.99 * 1.04 + 0.01 * 0.
  EXPECT_NEAR(layer.running_mean.value(0), 0.0397f, 1e-6f);
  EXPECT_NEAR(layer.running_mean.value(1), 0.1099f, 1e-6f);
  EXPECT_NEAR(layer.running_var.value(0), 1.07475f, 1e-6f);
  EXPECT_NEAR(layer.running_var.value(1), 1.0296f, 1e-6f);
}

TEST(BatchRenormTest, PlainBatchNormalisationUntilTheWarmUpEnds) {
  BatchRenormSettings settings;
  settings.warmup_steps = 3;
  BatchRenorm layer = RandomLayer(5, settings);
  BatchRenormCache cache;
  Eigen::MatrixXf y;
  const Eigen::ArrayXd ones = Eigen::ArrayXd::Ones(5), zeros = Eigen::ArrayXd::Zero(5);
  for (int step = 0; step < 3; ++step) {
    // Far from the running statistics, so that renormalisation would show.
    const Eigen::MatrixXf x = RandomMatrix(5, 9, 10 + step, 2.0f).array() + 3.0f;
    ASSERT_EQ(layer.steps(), step);
    layer.ForwardTraining(x, cache, y);
    EXPECT_TRUE(cache.r.isOnes()) << step;
    EXPECT_TRUE(cache.d.isZero()) << step;
    EXPECT_TRUE(y.cast<double>().isApprox(Reference(layer, x, ones, zeros), 1e-5)) << step;
    layer.UpdateStatistics(cache);
  }

  // steps() == warmup_steps: r and d from the running statistics as they were before this batch.
  const Eigen::MatrixXf x = RandomMatrix(5, 9, 20, 2.0f).array() + 3.0f;
  const Eigen::ArrayXd running_mean = layer.running_mean.value.col(0).cast<double>().array();
  const Eigen::ArrayXd sigma_r = (layer.running_var.value.col(0).cast<double>().array() + kEpsilon).sqrt();
  Eigen::ArrayXd mean, var;
  RowStatistics(x, mean, var);
  const Eigen::ArrayXd r = ((var + kEpsilon).sqrt() / sigma_r).max(1.0 / 3).min(3.0);
  const Eigen::ArrayXd d = ((mean - running_mean) / sigma_r).max(-5.0).min(5.0);
  layer.ForwardTraining(x, cache, y);
  EXPECT_TRUE(cache.r.cast<double>().isApprox(r.matrix(), 1e-5));
  EXPECT_TRUE(cache.d.cast<double>().isApprox(d.matrix(), 1e-5));
  EXPECT_FALSE(cache.r.isOnes(0.1f));
  EXPECT_FALSE(cache.d.isZero(0.1f));
  EXPECT_TRUE(y.cast<double>().isApprox(Reference(layer, x, r, d), 1e-5));
  EXPECT_EQ(layer.running_mean.value.col(0).cast<double>(), running_mean.matrix());  // only Update moves them
}

TEST(BatchRenormTest, ClipsRAndDAtTheirLimits) {
  BatchRenormSettings settings;
  settings.warmup_steps = 10;
  BatchRenorm layer = RandomLayer(5, settings);
  layer.set_steps(10);
  const Eigen::MatrixXf x = RandomMatrix(5, 7, 6, 2.0f);
  Eigen::ArrayXf var_scale(5), d_target(5);
  var_scale << 1.0f / 16, 16.0f, 1.0f, 1.0f, 0.5f;  // r about 4, 1/4, 1, 1, sqrt(2)
  d_target << 0.0f, 0.0f, 7.0f, -7.0f, 1.2f;
  SetRunningStatistics(layer, x, var_scale, d_target);
  BatchRenormCache cache;
  Eigen::MatrixXf y;
  layer.ForwardTraining(x, cache, y);
  EXPECT_FLOAT_EQ(cache.r[0], 3.0f);         // r_max
  EXPECT_FLOAT_EQ(cache.r[1], 1.0f / 3.0f);  // 1 / r_max
  EXPECT_NEAR(cache.d[0], 0.0f, 1e-5f);
  EXPECT_NEAR(cache.d[1], 0.0f, 1e-5f);
  EXPECT_NEAR(cache.r[2], 1.0f, 1e-5f);
  EXPECT_NEAR(cache.r[3], 1.0f, 1e-5f);
  EXPECT_FLOAT_EQ(cache.d[2], 5.0f);   // d_max
  EXPECT_FLOAT_EQ(cache.d[3], -5.0f);  // -d_max
  EXPECT_GT(cache.r[4], 1.3f);         // inside both ranges
  EXPECT_LT(cache.r[4], 1.5f);
  EXPECT_NEAR(cache.d[4], 1.2f, 1e-5f);
  const Eigen::ArrayXd r = cache.r.cast<double>().array(), d = cache.d.cast<double>().array();
  EXPECT_TRUE(y.cast<double>().isApprox(Reference(layer, x, r, d), 1e-5));
}

TEST(BatchRenormTest, EvalUsesOnlyTheRunningStatistics) {
  BatchRenorm layer = RandomLayer(6);
  layer.running_mean.value = RandomMatrix(6, 1, 7);
  layer.running_var.value = RandomMatrix(6, 1, 8).array().abs() + 0.5f;
  const Eigen::MatrixXf x = RandomMatrix(6, 7, 9, 2.0f);
  Eigen::MatrixXf y;
  layer.ForwardEval(x, y);
  const Eigen::ArrayXd gamma = layer.weight.value.col(0).cast<double>().array();
  const Eigen::ArrayXd beta = layer.bias.value.col(0).cast<double>().array();
  const Eigen::ArrayXd mean = layer.running_mean.value.col(0).cast<double>().array();
  const Eigen::ArrayXd sigma = (layer.running_var.value.col(0).cast<double>().array() + kEpsilon).sqrt();
  const Eigen::MatrixXd expected =
      ((((x.cast<double>().array().colwise() - mean).colwise() / sigma).colwise() * gamma).colwise() + beta)
          .matrix();
  EXPECT_TRUE(y.cast<double>().isApprox(expected, 1e-5));

  // Column 3 alone, and with every other column changed, and past the warm-up: the same output.
  Eigen::MatrixXf single, other_batch = RandomMatrix(6, 7, 11, 10.0f), y_other;
  other_batch.col(3) = x.col(3);
  layer.ForwardEval(x.col(3), single);
  layer.set_steps(layer.settings().warmup_steps + 1);
  layer.ForwardEval(other_batch, y_other);
  EXPECT_TRUE(single.isApprox(y.col(3), 1e-6f));
  EXPECT_TRUE(y_other.col(3).isApprox(y.col(3), 1e-6f));
}

TEST(BatchRenormTest, ResetRestoresAFreshLayer) {
  BatchRenormSettings settings;
  settings.warmup_steps = 17;
  BatchRenorm layer = RandomLayer(4, settings);
  EXPECT_EQ(layer.weight.name, "brn.weight");
  EXPECT_EQ(layer.bias.name, "brn.bias");
  EXPECT_EQ(layer.running_mean.name, "brn.running_mean");
  EXPECT_EQ(layer.running_var.name, "brn.running_var");
  const Eigen::MatrixXf x = RandomMatrix(4, 6, 12);
  BatchRenormCache cache;
  Eigen::MatrixXf y, dx;
  layer.ForwardTraining(x, cache, y);
  layer.Backward(cache, RandomMatrix(4, 6, 13), dx, true);
  layer.UpdateStatistics(cache);
  layer.set_steps(40);

  layer.Reset();
  const BatchRenorm fresh(4, "brn", settings);
  const std::pair<const Parameter*, const Parameter*> pairs[] = {{&layer.weight, &fresh.weight},
                                                                 {&layer.bias, &fresh.bias},
                                                                 {&layer.running_mean, &fresh.running_mean},
                                                                 {&layer.running_var, &fresh.running_var}};
  for (const auto& [a, b] : pairs) {
    EXPECT_EQ(a->value, b->value) << a->name;
    EXPECT_TRUE(a->grad.isZero()) << a->name;
  }
  EXPECT_TRUE(layer.weight.value.isOnes());
  EXPECT_TRUE(layer.bias.value.isZero());
  EXPECT_TRUE(layer.running_mean.value.isZero());
  EXPECT_TRUE(layer.running_var.value.isOnes());
  EXPECT_EQ(layer.steps(), 0);
  EXPECT_EQ(layer.settings().warmup_steps, 17);
}

TEST(BatchRenormTest, InPlaceEqualsOutOfPlace) {
  BatchRenorm layer = RandomLayer(6);
  layer.set_steps(layer.settings().warmup_steps);
  const Eigen::MatrixXf x = RandomMatrix(6, 8, 4, 2.0f);
  Eigen::ArrayXf var_scale(6), d_target(6);
  var_scale << 0.5f, 2.0f, 0.3f, 4.0f, 0.6f, 1.5f;
  d_target << -1.5f, 1.0f, 2.0f, -0.5f, 0.7f, -2.5f;
  SetRunningStatistics(layer, x, var_scale, d_target);

  BatchRenormCache cache, in_place_cache;
  Eigen::MatrixXf y, in_place = x;
  layer.ForwardTraining(x, cache, y);
  layer.ForwardTraining(in_place, in_place_cache, in_place);
  EXPECT_EQ(in_place, y);
  EXPECT_EQ(in_place_cache.x_hat, cache.x_hat);
  EXPECT_EQ(in_place_cache.batch_mean, cache.batch_mean);
  EXPECT_EQ(in_place_cache.batch_var, cache.batch_var);

  in_place = x;
  layer.ForwardEval(x, y);
  layer.ForwardEval(in_place, in_place);
  EXPECT_EQ(in_place, y);

  const Eigen::MatrixXf dy = RandomMatrix(6, 8, 5);
  Eigen::MatrixXf dx, d = dy;
  layer.Backward(cache, dy, dx, true);
  const Eigen::MatrixXf weight_grad = layer.weight.grad, bias_grad = layer.bias.grad;
  layer.weight.grad.setConstant(7.0f);
  layer.bias.grad.setConstant(7.0f);
  layer.Backward(cache, d, d, false);
  EXPECT_EQ(d, dx);
  EXPECT_TRUE(layer.weight.grad.isConstant(7.0f));  // parameter_gradients false leaves them alone
  EXPECT_TRUE(layer.bias.grad.isConstant(7.0f));
  d = dy;
  layer.Backward(cache, d, d, true);
  EXPECT_EQ(d, dx);
  EXPECT_EQ(layer.weight.grad, weight_grad);
  EXPECT_EQ(layer.bias.grad, bias_grad);
}

}  // namespace
}  // namespace aprl
