// The Go1's wireless remote, as its 40 bytes arrive inside every low state: the sticks, the buttons, and
// what the operator means by them: the paper's pause (right stick pushed up past 0.5: stop collecting,
// hold the pose) and an emergency stop.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "aprl/robot/go1/wire_format.h"

namespace aprl {

// Button bits of bytes 2-3 (byte 2 bit 0 = bit 0), in the order of Unitree's public joystick header.
enum RemoteButton : uint16_t {
  kButtonR1 = 1 << 0,
  kButtonL1 = 1 << 1,
  kButtonStart = 1 << 2,
  kButtonSelect = 1 << 3,
  kButtonR2 = 1 << 4,
  kButtonL2 = 1 << 5,
  kButtonF1 = 1 << 6,
  kButtonF2 = 1 << 7,
  kButtonA = 1 << 8,
  kButtonB = 1 << 9,
  kButtonX = 1 << 10,
  kButtonY = 1 << 11,
  kButtonUp = 1 << 12,
  kButtonRight = 1 << 13,
  kButtonDown = 1 << 14,
  kButtonLeft = 1 << 15,
};

struct RemoteSettings {
  double pause_threshold = 0.5;                    // ry above it pauses collection (the paper's)
  uint16_t emergency_stop = kButtonL2 | kButtonB;  // all of these held: damping at once
};

struct RemoteState {
  uint16_t buttons = 0;
  float lx = 0, rx = 0, ry = 0, l2 = 0, ly = 0;  // sticks and trigger, -1..1

  bool Held(uint16_t mask) const { return (buttons & mask) == mask; }
};

// The remote in the 40 wireless bytes of a state packet.
RemoteState DecodeRemote(std::span<const uint8_t, go1::kRemoteSize> bytes);
// The 40 bytes for `remote` (the emulator and tests).
std::array<uint8_t, go1::kRemoteSize> EncodeRemote(const RemoteState& remote);

// Whether the operator pauses data collection (and the policy holds the pose).
bool PauseRequested(const RemoteState& remote, const RemoteSettings& settings);
// Whether the operator asks for an emergency stop.
bool EmergencyStopRequested(const RemoteState& remote, const RemoteSettings& settings);

}  // namespace aprl
