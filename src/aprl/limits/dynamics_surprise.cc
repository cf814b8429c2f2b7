#include "aprl/limits/dynamics_surprise.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "aprl/core/error.h"

namespace aprl {
namespace {

// Bumped whenever SaveState's layout changes.
constexpr double kStateLayoutVersion = 1;
constexpr int kHeaderSize = 3;  // version, obs_dim, count

}  // namespace

DynamicsSurprise::DynamicsSurprise(const LimitsSettings& settings, int obs_dim)
    : obs_dim_(obs_dim),
      normalize_(settings.error_normalization == "observation_std"),
      mean_(Eigen::VectorXd::Zero(obs_dim > 0 ? obs_dim : 0)),
      m2_(Eigen::VectorXd::Zero(obs_dim > 0 ? obs_dim : 0)),
      std_(obs_dim > 0 ? obs_dim : 0),
      scale_(Eigen::VectorXf::Ones(obs_dim > 0 ? obs_dim : 0)) {
  if (obs_dim <= 0) {
    throw std::invalid_argument("DynamicsSurprise: the observation size must be positive");
  }
  if (!normalize_ && settings.error_normalization != "none") {
    throw std::invalid_argument("limits.error_normalization must be none or observation_std; got \"" +
                                settings.error_normalization + "\"");
  }
}

double DynamicsSurprise::MeanScaledSquare(const Eigen::MatrixXf& residual) const {
  if (residual.size() == 0) return 0.0;
  double sum = 0.0;
  if (normalize_) {
    for (Eigen::Index j = 0; j < residual.cols(); ++j) {
      sum += residual.col(j).cwiseQuotient(scale_).cast<double>().squaredNorm();
    }
  } else {
    sum = residual.cast<double>().squaredNorm();
  }
  return sum / static_cast<double>(residual.size());
}

double DynamicsSurprise::NewestError(const DynamicsModel& model, const ConstMatrixRef& observation,
                                     const ConstMatrixRef& action, const ConstMatrixRef& next_observation) {
  if (observation.rows() != obs_dim_ || next_observation.rows() != obs_dim_ || observation.cols() != 1 ||
      action.cols() != 1 || next_observation.cols() != 1) {
    throw std::invalid_argument("DynamicsSurprise::NewestError takes one transition with observations of " +
                                std::to_string(obs_dim_) + " values");
  }
  model.PredictionResiduals(observation, action, next_observation, newest_);
  const double error = MeanScaledSquare(newest_.residual);
  AddObservation(next_observation.col(0));
  return error;
}

double DynamicsSurprise::RecentError(const DynamicsModel& model, const ReplayBuffer& buffer) {
  if (buffer.size() == 0) return 0.0;
  buffer.Recent(kRecentTransitions, &recent_batch_);
  model.PredictionResiduals(recent_batch_.observation, recent_batch_.action, recent_batch_.next_observation,
                            recent_);
  return MeanScaledSquare(recent_.residual);
}

void DynamicsSurprise::AddObservation(const Eigen::Ref<const Eigen::VectorXf>& observation) {
  ++count_;
  const double n = static_cast<double>(count_);
  for (int d = 0; d < obs_dim_; ++d) {
    const double x = observation[d];
    const double delta = x - mean_[d];
    mean_[d] += delta / n;
    m2_[d] += delta * (x - mean_[d]);
  }
  if (normalize_) UpdateScale();
}

void DynamicsSurprise::UpdateScale() {
  if (count_ < 2) {
    scale_.setOnes();
    return;
  }
  std_ = (m2_ / static_cast<double>(count_)).cwiseMax(0.0).cwiseSqrt();
  const double largest = std_.maxCoeff();
  if (!(largest > 0.0)) {
    scale_.setOnes();
    return;
  }
  scale_ = std_.cwiseMax(kRelativeStdFloor * largest).cast<float>();
}

std::vector<double> DynamicsSurprise::SaveState() const {
  std::vector<double> out = {kStateLayoutVersion, static_cast<double>(obs_dim_), static_cast<double>(count_)};
  out.reserve(kHeaderSize + 2 * obs_dim_);
  out.insert(out.end(), mean_.data(), mean_.data() + obs_dim_);
  out.insert(out.end(), m2_.data(), m2_.data() + obs_dim_);
  return out;
}

void DynamicsSurprise::RestoreState(const std::vector<double>& state) {
  if (state.empty() || state[0] != kStateLayoutVersion) {
    throw InputError("dynamics surprise state has layout version " +
                     (state.empty() ? std::string("(none)") : std::to_string(state[0])) + ", expected " +
                     std::to_string(static_cast<int>(kStateLayoutVersion)) +
                     "; the checkpoint was written by another version of aprl");
  }
  const size_t expected = kHeaderSize + 2 * static_cast<size_t>(obs_dim_);
  if (state.size() != expected || state[1] != obs_dim_) {
    throw InputError("dynamics surprise state does not match " + std::to_string(obs_dim_) +
                     " observation dimensions (" + std::to_string(state.size()) + " values, expected " +
                     std::to_string(expected) + "); the checkpoint belongs to another setup");
  }
  if (!(state[2] >= 0))
    throw InputError("dynamics surprise state has a negative count; the checkpoint is damaged");
  count_ = static_cast<int64_t>(state[2]);
  mean_ = Eigen::Map<const Eigen::VectorXd>(state.data() + kHeaderSize, obs_dim_);
  m2_ = Eigen::Map<const Eigen::VectorXd>(state.data() + kHeaderSize + obs_dim_, obs_dim_);
  if (normalize_) {
    UpdateScale();
  } else {
    scale_.setOnes();
  }
}

}  // namespace aprl
