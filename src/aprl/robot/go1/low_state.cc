#include "aprl/robot/go1/low_state.h"

#include <algorithm>

#include "aprl/robot/go1/byte_io.h"

namespace aprl {
namespace {

size_t MotorOffset(int motor) { return go1::kStateMotorOffset + motor * go1::kStateMotorStride; }

template <size_t N, typename T>
void PutArray(std::span<uint8_t> packet, size_t offset, const std::array<T, N>& values) {
  for (size_t i = 0; i < N; ++i) PutLittleEndian<T>(packet, offset + i * sizeof(T), values[i]);
}

template <size_t N, typename T>
void GetArray(std::span<const uint8_t> packet, size_t offset, std::array<T, N>& values) {
  for (size_t i = 0; i < N; ++i) values[i] = GetLittleEndian<T>(packet, offset + i * sizeof(T));
}

}  // namespace

PacketShape StateShape(size_t size) { return {size, go1::kStateCrcOffset, go1::kStateCrcBytes, false}; }

std::vector<uint8_t> EncodeLowState(const LowState& state, size_t size) {
  std::vector<uint8_t> packet(size, 0);
  const size_t imu = go1::kImuOffset;
  PutArray(packet, imu + go1::kImuQuaternion, state.imu.quaternion);
  PutArray(packet, imu + go1::kImuGyro, state.imu.gyroscope);
  PutArray(packet, imu + go1::kImuAccel, state.imu.accelerometer);
  PutArray(packet, imu + go1::kImuRpy, state.imu.rpy);
  PutLittleEndian<int8_t>(packet, imu + go1::kImuTemperature, state.imu.temperature);
  for (int m = 0; m < go1::kMotorSlots; ++m) {
    const MotorState& s = state.motors[m];
    const size_t at = MotorOffset(m);
    packet[at + go1::kStMode] = s.mode;
    PutLittleEndian<float>(packet, at + go1::kStQ, s.q);
    PutLittleEndian<float>(packet, at + go1::kStDq, s.dq);
    PutLittleEndian<float>(packet, at + go1::kStDdq, s.ddq);
    PutLittleEndian<float>(packet, at + go1::kStTau, s.tau_est);
    PutLittleEndian<int8_t>(packet, at + go1::kStTemperature, s.temperature);
  }
  PutArray(packet, go1::kFootForceOffset, state.foot_force);
  PutArray(packet, go1::kFootForceEstOffset, state.foot_force_est);
  PutLittleEndian<uint32_t>(packet, go1::kTickOffset, state.tick);
  std::copy(state.wireless.begin(), state.wireless.end(), packet.begin() + go1::kStateWirelessOffset);
  SealPacket(packet, StateShape(size));
  return packet;
}

std::optional<LowState> DecodeLowState(std::span<const uint8_t> packet, PacketError* error, size_t size) {
  *error = CheckPacket(packet, StateShape(size));
  if (*error != PacketError::kNone) return std::nullopt;
  LowState state;
  const size_t imu = go1::kImuOffset;
  GetArray(packet, imu + go1::kImuQuaternion, state.imu.quaternion);
  GetArray(packet, imu + go1::kImuGyro, state.imu.gyroscope);
  GetArray(packet, imu + go1::kImuAccel, state.imu.accelerometer);
  GetArray(packet, imu + go1::kImuRpy, state.imu.rpy);
  state.imu.temperature = GetLittleEndian<int8_t>(packet, imu + go1::kImuTemperature);
  for (int m = 0; m < go1::kMotorSlots; ++m) {
    MotorState& s = state.motors[m];
    const size_t at = MotorOffset(m);
    s.mode = packet[at + go1::kStMode];
    s.q = GetLittleEndian<float>(packet, at + go1::kStQ);
    s.dq = GetLittleEndian<float>(packet, at + go1::kStDq);
    s.ddq = GetLittleEndian<float>(packet, at + go1::kStDdq);
    s.tau_est = GetLittleEndian<float>(packet, at + go1::kStTau);
    s.temperature = GetLittleEndian<int8_t>(packet, at + go1::kStTemperature);
  }
  GetArray(packet, go1::kFootForceOffset, state.foot_force);
  GetArray(packet, go1::kFootForceEstOffset, state.foot_force_est);
  state.tick = GetLittleEndian<uint32_t>(packet, go1::kTickOffset);
  std::copy_n(packet.begin() + go1::kStateWirelessOffset, go1::kRemoteSize, state.wireless.begin());
  return state;
}

}  // namespace aprl
