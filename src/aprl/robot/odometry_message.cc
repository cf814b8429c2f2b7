#include "aprl/robot/odometry_message.h"

#include <cmath>
#include <cstring>

#include "aprl/robot/go1/byte_io.h"

namespace aprl {
namespace {

constexpr char kMagic[4] = {'A', 'O', 'D', '1'};
constexpr size_t kVelocityAt = 20, kPositionAt = 32, kOrientationAt = 44;

template <int N>
void PutFloats(std::span<uint8_t> packet, size_t offset, const Eigen::Matrix<double, N, 1>& v) {
  for (int i = 0; i < N; ++i) PutLittleEndian(packet, offset + 4 * i, static_cast<float>(v[i]));
}

template <int N>
Eigen::Matrix<double, N, 1> GetFloats(std::span<const uint8_t> packet, size_t offset) {
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = GetLittleEndian<float>(packet, offset + 4 * i);
  return v;
}

}  // namespace

std::vector<uint8_t> EncodeOdometry(const OdometrySample& sample) {
  std::vector<uint8_t> packet(kOdometrySize, 0);
  std::memcpy(packet.data(), kMagic, sizeof(kMagic));
  PutLittleEndian(packet, 4, sample.sequence);
  PutLittleEndian(packet, 8, sample.time);
  PutLittleEndian(packet, 16, sample.fields);
  PutFloats<3>(packet, kVelocityAt, sample.velocity);
  PutFloats<3>(packet, kPositionAt, sample.position);
  PutFloats<4>(packet, kOrientationAt, sample.orientation);
  return packet;
}

std::optional<OdometrySample> DecodeOdometry(std::span<const uint8_t> datagram, std::string* why) {
  auto refuse = [why](const std::string& reason) -> std::optional<OdometrySample> {
    if (why != nullptr) *why = reason;
    return std::nullopt;
  };
  if (datagram.size() != kOdometrySize)
    return refuse(std::to_string(datagram.size()) + " bytes, not " + std::to_string(kOdometrySize));
  if (std::memcmp(datagram.data(), kMagic, sizeof(kMagic)) != 0) return refuse("no \"AOD1\" magic");
  OdometrySample s;
  s.sequence = GetLittleEndian<uint32_t>(datagram, 4);
  s.time = GetLittleEndian<double>(datagram, 8);
  s.fields = GetLittleEndian<uint32_t>(datagram, 16) & (kOdometryHasVelocity | kOdometryHasPose);
  s.velocity = GetFloats<3>(datagram, kVelocityAt);
  s.position = GetFloats<3>(datagram, kPositionAt);
  s.orientation = GetFloats<4>(datagram, kOrientationAt);
  if (s.fields == 0) return refuse("neither the velocity nor the pose is marked valid");
  const bool finite = std::isfinite(s.time) && (!s.has_velocity() || s.velocity.allFinite()) &&
                      (!s.has_pose() || (s.position.allFinite() && s.orientation.allFinite()));
  if (!finite) return refuse("a value that is not finite");
  if (s.has_pose() && s.orientation.norm() < 0.5)
    return refuse("an orientation that is not a unit quaternion");
  if (s.has_pose()) s.orientation.normalize();
  return s;
}

}  // namespace aprl
