#include "aprl/robot/odometry_receiver.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>

namespace aprl {

OdometryReceiver::OdometryReceiver(const OdometrySettings& settings)
    : settings_(settings), socket_(settings.port), start_(std::chrono::steady_clock::now()) {}

OdometryReceiver::~OdometryReceiver() { Stop(); }

void OdometryReceiver::Start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { Loop(); });
}

void OdometryReceiver::Stop() {
  if (!running_.exchange(false)) return;
  thread_.join();
}

double OdometryReceiver::Now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void OdometryReceiver::Loop() {
  std::array<uint8_t, 256> buffer;
  while (running_) {
    const std::optional<size_t> n = socket_.Receive(buffer, 0.005);
    if (!n) continue;
    const double now = Now();
    std::optional<OdometrySample> sample;
    if (*n <= buffer.size()) sample = DecodeOdometry(std::span(buffer).first(*n));
    std::lock_guard lock(mutex_);
    if (sample) {
      Accept(*sample, now);
    } else {
      ++counters_.refused;
    }
  }
}

void OdometryReceiver::Accept(const OdometrySample& sample, double now) {
  if (newest_ && sample.time <= newest_->time) {
    // an older time after a long silence is a restarted sender (its clock began again); otherwise the
    // sample is replayed or overtaken, and using it would move the velocity backwards in time
    if (now - newest_arrival_ < settings_.restart_after) {
      ++counters_.stale;
      return;
    }
    reference_pose_.reset();
  }
  newest_ = sample;
  newest_arrival_ = now;
  ++counters_.received;
  if (sample.has_velocity()) {
    velocity_sum_ += sample.velocity;
    ++velocity_count_;
  }
}

Eigen::Vector3d OdometryReceiver::PoseVelocity() {
  if (!reference_pose_ || !reference_pose_->has_pose()) {
    reference_pose_ = newest_;
    return held_;
  }
  const double dt = newest_->time - reference_pose_->time;
  if (dt <= 0) return held_;  // no new pose since the previous step
  const Eigen::Vector4d& q = reference_pose_->orientation;
  const Eigen::Matrix3d world_from_trunk = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  const Eigen::Vector3d v =
      world_from_trunk.transpose() * (newest_->position - reference_pose_->position) / dt;
  reference_pose_ = newest_;
  return v.cwiseMax(-settings_.max_speed).cwiseMin(settings_.max_speed);
}

std::optional<Eigen::Vector3d> OdometryReceiver::TakeVelocity() {
  std::lock_guard lock(mutex_);
  ++counters_.taken;
  const double age = newest_ ? Now() - newest_arrival_ : -1;
  if (newest_) age_ms_.Add(1000 * age);
  if (!newest_ || age > settings_.timeout) {
    ++counters_.missing;
    return std::nullopt;
  }
  const bool pose = newest_->has_pose() && (settings_.from_pose || !newest_->has_velocity());
  if (pose) {
    held_ = PoseVelocity();
  } else if (velocity_count_ > 0) {
    held_ = velocity_sum_ / velocity_count_;
  } else {
    held_ = newest_->velocity;
  }
  velocity_sum_.setZero();
  velocity_count_ = 0;
  return held_;
}

void OdometryReceiver::Reset() {
  std::lock_guard lock(mutex_);
  velocity_sum_.setZero();
  velocity_count_ = 0;
  held_.setZero();
  reference_pose_ = newest_;
}

bool OdometryReceiver::heard(double* age_s) const {
  std::lock_guard lock(mutex_);
  if (age_s != nullptr) *age_s = newest_ ? Now() - newest_arrival_ : 0;
  return newest_.has_value();
}

OdometryCounters OdometryReceiver::counters() const {
  std::lock_guard lock(mutex_);
  OdometryCounters c = counters_;
  const std::vector<double>& ages = age_ms_.values();
  c.age_p50_ms = Percentile(ages, 0.5);
  c.age_p99_ms = Percentile(ages, 0.99);
  c.age_max_ms = ages.empty() ? 0 : *std::max_element(ages.begin(), ages.end());
  return c;
}

}  // namespace aprl
