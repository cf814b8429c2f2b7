// The low-level state: what the motor board sends about every 1 ms (820 bytes by default, 807 selectable).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "aprl/robot/go1/packet_check.h"
#include "aprl/robot/go1/wire_format.h"

namespace aprl {

struct ImuState {
  std::array<float, 4> quaternion{1, 0, 0, 0};  // w, x, y, z
  std::array<float, 3> gyroscope{};             // rad/s, body frame
  std::array<float, 3> accelerometer{};         // m/s², body frame (includes gravity)
  std::array<float, 3> rpy{};                   // rad
  int8_t temperature = 0;                       // °C
};

struct MotorState {
  uint8_t mode = 0;
  float q = 0;             // rad
  float dq = 0;            // rad/s
  float ddq = 0;           // rad/s²
  float tau_est = 0;       // N·m
  int8_t temperature = 0;  // °C
};

struct LowState {
  ImuState imu;
  std::array<MotorState, go1::kMotorSlots> motors;
  std::array<int16_t, 4> foot_force{};  // raw sensor values, legs FR, FL, RR, RL
  std::array<int16_t, 4> foot_force_est{};
  uint32_t tick = 0;  // ms
  std::array<uint8_t, go1::kRemoteSize> wireless{};
};

// The shape of a state packet of `size` bytes (kStateSize or kStateSizeShort).
PacketShape StateShape(size_t size = go1::kStateSize);
// The packet for `state` (the emulator's side), `size` bytes long.
std::vector<uint8_t> EncodeLowState(const LowState& state, size_t size = go1::kStateSize);
// The state in `packet` if it has `size` bytes, the header and a matching CRC; else nullopt with `error`.
std::optional<LowState> DecodeLowState(std::span<const uint8_t> packet, PacketError* error,
                                       size_t size = go1::kStateSize);

}  // namespace aprl
