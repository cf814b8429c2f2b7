// The low-level command: what the driver sends the motor board every 2 ms (614 bytes on the wire).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "aprl/robot/go1/packet_check.h"
#include "aprl/robot/go1/wire_format.h"

namespace aprl {

// One motor's command; the board applies τ = tau + kp·(q − q_meas) + kd·(dq − dq_meas).
struct MotorCommand {
  uint8_t mode = go1::kModeIdle;
  float q = go1::kPosStop;   // rad
  float dq = go1::kVelStop;  // rad/s
  float tau = 0;             // N·m, sent as round(τ·256)
  float kp = 0;              // N·m/rad, sent as round(Kp·32)
  float kd = 0;              // N·m·s/rad, sent as round(Kd·16)
};

struct LowCommand {
  std::array<MotorCommand, go1::kMotorSlots> motors;
  std::array<uint8_t, go1::kRemoteSize> wireless{};
};

using CommandPacket = std::array<uint8_t, go1::kCommandSize>;

inline constexpr PacketShape kCommandShape = {go1::kCommandSize, go1::kCommandCrcOffset,
                                              go1::kCommandCrcBytes, true};

// The packet for `command`; fixed-point fields are rounded and saturated to their integer range.
CommandPacket EncodeLowCommand(const LowCommand& command);
// The command in `packet` (the emulator's side), or nullopt with `error` set when the packet is refused.
std::optional<LowCommand> DecodeLowCommand(std::span<const uint8_t> packet, PacketError* error);

}  // namespace aprl
