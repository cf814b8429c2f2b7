#include "aprl/robot/odometry_publisher.h"

namespace aprl {

OdometryPublisher::OdometryPublisher(const OdometryStreamSettings& settings)
    : settings_(settings), socket_(0), rng_(settings.seed, "odometry_stream") {
  socket_.SetPeer(settings.host, settings.port);
}

void OdometryPublisher::Tick(double now, const Eigen::Vector3d& trunk_velocity,
                             const Eigen::Vector3d& position, const Eigen::Vector4d& orientation) {
  if (now >= next_time_) {
    next_time_ = std::max(next_time_ + 1.0 / settings_.hz, now);  // a late tick does not send a burst
    if (rng_.Uniform() < settings_.loss) {
      ++counters_.lost;
    } else {
      OdometrySample s;
      s.sequence = sequence_++;
      s.time = now;
      s.fields = kOdometryHasVelocity | kOdometryHasPose;
      s.velocity = trunk_velocity;
      s.position = position;
      s.orientation = orientation;
      const double position_noise = settings_.noise / settings_.hz;
      for (int i = 0; i < 3; ++i) {
        s.velocity[i] += settings_.noise * rng_.Normal();
        s.position[i] += position_noise * rng_.Normal();
      }
      outbox_.emplace_back(now + settings_.latency, EncodeOdometry(s));
    }
  }
  while (!outbox_.empty() && outbox_.front().first <= now) {
    counters_.sent += socket_.Send(outbox_.front().second) ? 1 : 0;
    outbox_.pop_front();
  }
}

}  // namespace aprl
