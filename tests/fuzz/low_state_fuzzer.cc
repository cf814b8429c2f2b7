// libFuzzer target for the decoders of what arrives from the network: any bytes must be either refused
// with a counted reason or decoded into a state that encodes and decodes back to itself; never a crash.
#include <cstdlib>
#include <cstring>

#include "aprl/robot/go1/low_command.h"
#include "aprl/robot/go1/low_state.h"

namespace {

// Field-wise equality by bits, so NaN payloads compare too.
template <typename T>
bool SameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool SameState(const aprl::LowState& a, const aprl::LowState& b) {
  bool same = SameBits(a.imu.quaternion, b.imu.quaternion) && SameBits(a.imu.gyroscope, b.imu.gyroscope) &&
              SameBits(a.imu.accelerometer, b.imu.accelerometer) && SameBits(a.imu.rpy, b.imu.rpy) &&
              a.imu.temperature == b.imu.temperature && a.foot_force == b.foot_force &&
              a.foot_force_est == b.foot_force_est && a.tick == b.tick && a.wireless == b.wireless;
  for (size_t m = 0; m < a.motors.size(); ++m) {
    same = same && a.motors[m].mode == b.motors[m].mode && SameBits(a.motors[m].q, b.motors[m].q) &&
           SameBits(a.motors[m].dq, b.motors[m].dq) && SameBits(a.motors[m].ddq, b.motors[m].ddq) &&
           SameBits(a.motors[m].tau_est, b.motors[m].tau_est) &&
           a.motors[m].temperature == b.motors[m].temperature;
  }
  return same;
}

void CheckState(std::span<const uint8_t> bytes, size_t size) {
  aprl::PacketError error;
  const auto state = aprl::DecodeLowState(bytes, &error, size);
  if (state.has_value() != (error == aprl::PacketError::kNone)) std::abort();
  if (!state) return;
  aprl::PacketError again;
  const auto back = aprl::DecodeLowState(aprl::EncodeLowState(*state, size), &again, size);
  if (!back || !SameState(*state, *back)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> bytes(data, size);
  CheckState(bytes, aprl::go1::kStateSize);
  CheckState(bytes, aprl::go1::kStateSizeShort);
  aprl::PacketError error;
  const auto command = aprl::DecodeLowCommand(bytes, &error);
  if (command.has_value() != (error == aprl::PacketError::kNone)) std::abort();
  // Most random inputs fail the length or CRC check; also feed the payload sealed, so the field decoding
  // itself is exercised on arbitrary bytes.
  if (size >= aprl::go1::kStateSizeShort) {
    std::vector<uint8_t> sealed(data, data + aprl::go1::kStateSizeShort);
    aprl::SealPacket(sealed, aprl::StateShape(aprl::go1::kStateSizeShort));
    CheckState(sealed, aprl::go1::kStateSizeShort);
  }
  return 0;
}
