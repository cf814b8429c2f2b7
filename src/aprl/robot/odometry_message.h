// The odometry stream's datagram: the trunk's velocity and/or pose from an external tracker (a
// motion-capture or tracking-camera bridge on the robot's network, or `aprl emulate-go1 --odometry-port`).
// 60 bytes, little endian, one sample per UDP datagram (docs/real_robot.md, "Odometry"):
//   0  char[4]    magic "AOD1"
//   4  uint32     sequence number (informative; order is judged by the time)
//   8  float64    time, s, on the sender's monotonic clock (differences between samples are used)
//  16  uint32     fields: bit 0 the velocity is valid, bit 1 the pose is valid
//  20  float32[3] velocity, m/s, in the trunk frame (x forward, y left, z up)
//  32  float32[3] position of the trunk, m, in the tracker's world frame (z up)
//  44  float32[4] orientation of the trunk, quaternion w, x, y, z (trunk to world)
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace aprl {

inline constexpr size_t kOdometrySize = 60;
inline constexpr uint32_t kOdometryHasVelocity = 1u << 0;
inline constexpr uint32_t kOdometryHasPose = 1u << 1;

struct OdometrySample {
  uint32_t sequence = 0;
  double time = 0;  // s, sender's clock
  uint32_t fields = 0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d orientation{1, 0, 0, 0};
  bool has_velocity() const { return (fields & kOdometryHasVelocity) != 0; }
  bool has_pose() const { return (fields & kOdometryHasPose) != 0; }
};

std::vector<uint8_t> EncodeOdometry(const OdometrySample& sample);
// The sample of a datagram, or nullopt with `why` (when given) saying what was wrong: its length, its
// magic, no valid field, or a value that is not finite.
std::optional<OdometrySample> DecodeOdometry(std::span<const uint8_t> datagram, std::string* why = nullptr);

}  // namespace aprl
