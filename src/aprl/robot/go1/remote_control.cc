#include "aprl/robot/go1/remote_control.h"

#include <cmath>

#include "aprl/robot/go1/byte_io.h"

namespace aprl {

RemoteState DecodeRemote(std::span<const uint8_t, go1::kRemoteSize> bytes) {
  RemoteState r;
  r.buttons = GetLittleEndian<uint16_t>(bytes, go1::kRemoteButtons);
  r.lx = GetLittleEndian<float>(bytes, go1::kRemoteLx);
  r.rx = GetLittleEndian<float>(bytes, go1::kRemoteRx);
  r.ry = GetLittleEndian<float>(bytes, go1::kRemoteRy);
  r.l2 = GetLittleEndian<float>(bytes, go1::kRemoteL2);
  r.ly = GetLittleEndian<float>(bytes, go1::kRemoteLy);
  return r;
}

std::array<uint8_t, go1::kRemoteSize> EncodeRemote(const RemoteState& r) {
  std::array<uint8_t, go1::kRemoteSize> bytes{};
  PutLittleEndian<uint16_t>(bytes, go1::kRemoteButtons, r.buttons);
  PutLittleEndian<float>(bytes, go1::kRemoteLx, r.lx);
  PutLittleEndian<float>(bytes, go1::kRemoteRx, r.rx);
  PutLittleEndian<float>(bytes, go1::kRemoteRy, r.ry);
  PutLittleEndian<float>(bytes, go1::kRemoteL2, r.l2);
  PutLittleEndian<float>(bytes, go1::kRemoteLy, r.ly);
  return bytes;
}

bool PauseRequested(const RemoteState& remote, const RemoteSettings& settings) {
  // a NaN from a damaged remote frame compares false, so it never pauses by itself
  return std::isfinite(remote.ry) && remote.ry > settings.pause_threshold;
}

bool EmergencyStopRequested(const RemoteState& remote, const RemoteSettings& settings) {
  return settings.emergency_stop != 0 && remote.Held(settings.emergency_stop);
}

}  // namespace aprl
