#include "aprl/robot/go1/low_command.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aprl/robot/go1/byte_io.h"

namespace aprl {
namespace {

template <typename T>
T FixedPoint(float value, double scale) {
  const double scaled = std::round(static_cast<double>(value) * scale);
  const double low = std::numeric_limits<T>::min(), high = std::numeric_limits<T>::max();
  return static_cast<T>(std::isnan(scaled) ? 0 : std::clamp(scaled, low, high));
}

size_t MotorOffset(int motor) { return go1::kCommandMotorOffset + motor * go1::kCommandMotorStride; }

}  // namespace

CommandPacket EncodeLowCommand(const LowCommand& command) {
  CommandPacket packet{};
  for (int m = 0; m < go1::kMotorSlots; ++m) {
    const MotorCommand& c = command.motors[m];
    const size_t at = MotorOffset(m);
    packet[at + go1::kCmdMode] = c.mode;
    PutLittleEndian<float>(packet, at + go1::kCmdQ, c.q);
    PutLittleEndian<float>(packet, at + go1::kCmdDq, c.dq);
    PutLittleEndian<int16_t>(packet, at + go1::kCmdTau, FixedPoint<int16_t>(c.tau, go1::kTauScale));
    PutLittleEndian<uint16_t>(packet, at + go1::kCmdKp, FixedPoint<uint16_t>(c.kp, go1::kKpScale));
    PutLittleEndian<uint16_t>(packet, at + go1::kCmdKd, FixedPoint<uint16_t>(c.kd, go1::kKdScale));
  }
  std::copy(command.wireless.begin(), command.wireless.end(), packet.begin() + go1::kCommandWirelessOffset);
  SealPacket(packet, kCommandShape);
  return packet;
}

std::optional<LowCommand> DecodeLowCommand(std::span<const uint8_t> packet, PacketError* error) {
  *error = CheckPacket(packet, kCommandShape);
  if (*error != PacketError::kNone) return std::nullopt;
  LowCommand command;
  for (int m = 0; m < go1::kMotorSlots; ++m) {
    MotorCommand& c = command.motors[m];
    const size_t at = MotorOffset(m);
    c.mode = packet[at + go1::kCmdMode];
    c.q = GetLittleEndian<float>(packet, at + go1::kCmdQ);
    c.dq = GetLittleEndian<float>(packet, at + go1::kCmdDq);
    c.tau = static_cast<float>(GetLittleEndian<int16_t>(packet, at + go1::kCmdTau) / go1::kTauScale);
    c.kp = static_cast<float>(GetLittleEndian<uint16_t>(packet, at + go1::kCmdKp) / go1::kKpScale);
    c.kd = static_cast<float>(GetLittleEndian<uint16_t>(packet, at + go1::kCmdKd) / go1::kKdScale);
  }
  std::copy_n(packet.begin() + go1::kCommandWirelessOffset, go1::kRemoteSize, command.wireless.begin());
  return command;
}

}  // namespace aprl
