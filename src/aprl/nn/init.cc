#include "aprl/nn/init.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

namespace aprl {

void InitOrthogonal(Eigen::MatrixXf& w, float gain, Rng& rng) {
  const Eigen::Index rows = w.rows(), cols = w.cols();
  const Eigen::Index tall = std::max(rows, cols), wide = std::min(rows, cols);
  Eigen::MatrixXd a(tall, wide);
  for (Eigen::Index j = 0; j < wide; ++j) {
    for (Eigen::Index i = 0; i < tall; ++i) a(i, j) = rng.Normal();
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(tall, wide);
  // Fixing the signs by R's diagonal makes the distribution uniform over orthogonal matrices.
  const Eigen::MatrixXd r = qr.matrixQR().topRows(wide).triangularView<Eigen::Upper>();
  for (Eigen::Index j = 0; j < wide; ++j) {
    if (r(j, j) < 0) q.col(j) *= -1.0;
  }
  w = (rows >= cols ? q : Eigen::MatrixXd(q.transpose())).cast<float>() * gain;
}

void InitXavierUniform(Eigen::MatrixXf& w, Rng& rng) {
  const double limit = std::sqrt(6.0 / static_cast<double>(w.rows() + w.cols()));
  for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = static_cast<float>(rng.Uniform(-limit, limit));
}

}  // namespace aprl
