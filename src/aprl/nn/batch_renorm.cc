#include "aprl/nn/batch_renorm.h"

#include <initializer_list>

namespace aprl {

BatchRenorm::BatchRenorm(int features, const std::string& name, const BatchRenormSettings& settings)
    : weight(name + ".weight", features, 1),
      bias(name + ".bias", features, 1),
      running_mean(name + ".running_mean", features, 1),
      running_var(name + ".running_var", features, 1),
      settings_(settings),
      sum_dy_(features),
      sum_dy_x_hat_(features),
      gain_(features) {
  Reset();
}

void BatchRenorm::ForwardTraining(const ConstMatrixRef& x, BatchRenormCache& cache,
                                  Eigen::MatrixXf& y) const {
  const Eigen::Index features = x.rows(), columns = x.cols();
  cache.x_hat.resize(features, columns);
  for (Eigen::VectorXf* v : {&cache.inv_std, &cache.r, &cache.d, &cache.batch_mean, &cache.batch_var}) {
    v->resize(features);
  }
  // Sums of the differences from the first column give mean and variance in one pass, without the
  // cancellation that raw sums of squares suffer when |mean| >> std.
  auto mean = cache.batch_mean.array(), var = cache.batch_var.array();
  const auto shift = x.col(0).array();
  mean.setZero();
  var.setZero();
  for (Eigen::Index j = 1; j < columns; ++j) {
    mean += x.col(j).array() - shift;
    var += (x.col(j).array() - shift).square();
  }
  mean /= static_cast<float>(columns);
  var = (var / static_cast<float>(columns) - mean.square()).max(0.0f);
  mean += shift;

  const float epsilon = settings_.epsilon;
  auto inv_std = cache.inv_std.array(), r = cache.r.array(), d = cache.d.array();
  inv_std = (var + epsilon).rsqrt();
  if (steps_ < settings_.warmup_steps) {
    r.setOnes();
    d.setZero();
  } else {
    const auto running_variance = running_var.value.col(0).array() + epsilon;
    r = ((var + epsilon) / running_variance).sqrt().max(1.0f / settings_.r_max).min(settings_.r_max);
    d = ((mean - running_mean.value.col(0).array()) * running_variance.rsqrt())
            .max(-settings_.d_max)
            .min(settings_.d_max);
  }

  y.resize(features, columns);
  const auto gamma = weight.value.col(0).array(), beta = bias.value.col(0).array();
  // Column by column, so that x_hat's column is still in L1 when y's is written, and y may alias x.
  for (Eigen::Index j = 0; j < columns; ++j) {
    cache.x_hat.col(j).array() = (x.col(j).array() - mean) * inv_std;
    y.col(j).array() = gamma * (r * cache.x_hat.col(j).array() + d) + beta;
  }
}

void BatchRenorm::ForwardEval(const ConstMatrixRef& x, Eigen::MatrixXf& y) const {
  y.resize(x.rows(), x.cols());
  const auto mean = running_mean.value.col(0).array(), beta = bias.value.col(0).array();
  // An expression, evaluated again for every column: a stored vector would cost an allocation per call.
  const auto scale =
      weight.value.col(0).array() * (running_var.value.col(0).array() + settings_.epsilon).rsqrt();
  for (Eigen::Index j = 0; j < x.cols(); ++j) y.col(j).array() = (x.col(j).array() - mean) * scale + beta;
}

void BatchRenorm::Backward(const BatchRenormCache& cache, const Eigen::MatrixXf& dy, Eigen::MatrixXf& dx,
                           bool parameter_gradients) {
  const Eigen::Index columns = dy.cols();
  // One pass for both column sums: they give the parameter gradients and the means that dx subtracts.
  sum_dy_.setZero();
  sum_dy_x_hat_.setZero();
  for (Eigen::Index j = 0; j < columns; ++j) {
    sum_dy_ += dy.col(j).array();
    sum_dy_x_hat_ += dy.col(j).array() * cache.x_hat.col(j).array();
  }
  const auto r = cache.r.array();
  if (parameter_gradients) {
    weight.grad.col(0) = (r * sum_dy_x_hat_ + cache.d.array() * sum_dy_).matrix();
    bias.grad.col(0) = sum_dy_.matrix();
  }
  // dx = g (dy - mean(dy) - x_hat mean(dy x_hat)) with g = weight r / sigma_B per feature; multiplying the
  // sums by g / columns once leaves one multiply and two subtractions per element.
  gain_ = weight.value.col(0).array() * r * cache.inv_std.array();
  sum_dy_ *= gain_ / static_cast<float>(columns);
  sum_dy_x_hat_ *= gain_ / static_cast<float>(columns);
  dx.resize(dy.rows(), columns);
  for (Eigen::Index j = 0; j < columns; ++j) {
    dx.col(j).array() = gain_ * dy.col(j).array() - sum_dy_ - cache.x_hat.col(j).array() * sum_dy_x_hat_;
  }
}

void BatchRenorm::UpdateStatistics(const BatchRenormCache& cache) {
  const float keep = settings_.momentum, take = 1.0f - settings_.momentum;
  running_mean.value.col(0) = keep * running_mean.value.col(0) + take * cache.batch_mean;
  running_var.value.col(0) = keep * running_var.value.col(0) + take * cache.batch_var;
  ++steps_;
}

void BatchRenorm::Reset() {
  weight.value.setOnes();
  bias.value.setZero();
  running_mean.value.setZero();
  running_var.value.setOnes();
  weight.grad.setZero();
  bias.grad.setZero();
  steps_ = 0;
}

}  // namespace aprl
