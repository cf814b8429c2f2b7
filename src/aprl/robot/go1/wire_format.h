// Every constant of the Go1 low-level UDP link (spec/go1_low_level_protocol.md), in one place, so a
// correction found on a real robot is a one-line change. All multi-byte fields are little endian.
#pragma once

#include <cstddef>
#include <cstdint>

namespace aprl::go1 {

// Addresses.
inline constexpr char kRobotAddress[] = "192.168.123.10";
inline constexpr uint16_t kRobotPort = 8007;
inline constexpr uint16_t kLocalPort = 8080;

// Header, shared by command and state.
inline constexpr uint8_t kHead0 = 0xFE;
inline constexpr uint8_t kHead1 = 0xEF;
inline constexpr uint8_t kLowLevelFlag = 0xFF;
inline constexpr size_t kLevelFlagOffset = 2;
inline constexpr size_t kBandWidthOffset = 20;
inline constexpr uint8_t kBandWidth[2] = {0x3A, 0xC0};
inline constexpr size_t kHeaderSize = 22;

inline constexpr int kMotorSlots = 20;  // entries on the wire; motors 0..11 drive the joints

// Low command: 614 bytes.
inline constexpr size_t kCommandSize = 614;
inline constexpr size_t kCommandMotorOffset = 22;
inline constexpr size_t kCommandMotorStride = 27;
// within a motor entry
inline constexpr size_t kCmdMode = 0, kCmdQ = 1, kCmdDq = 5, kCmdTau = 9, kCmdKp = 11, kCmdKd = 13;
inline constexpr double kTauScale = 256;  // tau i16 = round(τ · 256)
inline constexpr double kKpScale = 32;    // Kp u16 = round(Kp · 32)
inline constexpr double kKdScale = 16;    // Kd u16 = round(Kd · 16)
inline constexpr size_t kCommandBmsOffset = 562;
inline constexpr size_t kCommandWirelessOffset = 566;
inline constexpr size_t kCommandCrcOffset = 610;
inline constexpr size_t kCommandCrcBytes = 608;         // the CRC covers bytes 0..607
inline constexpr uint32_t kCommandCrcXor = 0xEDCAB9DE;  // then XOR, then the bytes rotated (b1 b2 b3 b0)

inline constexpr uint8_t kModeServo = 0x0A;  // FOC closed loop
inline constexpr uint8_t kModeIdle = 0x00;
inline constexpr float kPosStop = 2.146e9f;  // q sentinel: no position loop
inline constexpr float kVelStop = 16000.0f;  // dq sentinel: no velocity loop

// Low state: 820 bytes by default (a public capture), 807 (free-dog-sdk) selectable; the same layout up
// to the CRC. The capture puts the CRC at 803, over bytes 0..799; the fields between the motors and the
// remote are placed to end there (BMS 24 bytes), which only a real capture can confirm.
inline constexpr size_t kStateSize = 820;
inline constexpr size_t kStateSizeShort = 807;
inline constexpr size_t kImuOffset =
    22;  // quaternion w,x,y,z f32[4], gyro f32[3], accel f32[3], rpy f32[3], temp i8
inline constexpr size_t kImuQuaternion = 0, kImuGyro = 16, kImuAccel = 28, kImuRpy = 40, kImuTemperature = 52;
inline constexpr size_t kStateMotorOffset = 75;
inline constexpr size_t kStateMotorStride = 32;
// within a motor entry
inline constexpr size_t kStMode = 0, kStQ = 1, kStDq = 5, kStDdq = 9, kStTau = 13, kStTemperature = 31;
inline constexpr size_t kStateBmsOffset = kStateMotorOffset + kMotorSlots * kStateMotorStride;  // 715
inline constexpr size_t kStateBmsSize = 24;
inline constexpr size_t kFootForceOffset = kStateBmsOffset + kStateBmsSize;  // i16[4], raw
inline constexpr size_t kFootForceEstOffset = kFootForceOffset + 8;          // i16[4]
inline constexpr size_t kTickOffset = kFootForceEstOffset + 8;               // u32, ms
inline constexpr size_t kStateWirelessOffset = kTickOffset + 4;              // u8[40]
inline constexpr size_t kStateCrcOffset = 803;
inline constexpr size_t kStateCrcBytes = 800;

// Wireless remote (40 bytes): head u8[2], buttons u16, then lx, rx, ry, L2, ly as f32.
inline constexpr size_t kRemoteSize = 40;
inline constexpr size_t kRemoteButtons = 2, kRemoteLx = 4, kRemoteRx = 8, kRemoteRy = 12, kRemoteL2 = 16,
                        kRemoteLy = 20;

// CRC-32 of the link: polynomial, initial value; no reflection, no final XOR.
inline constexpr uint32_t kCrcPolynomial = 0x04C11DB7;
inline constexpr uint32_t kCrcInit = 0xFFFFFFFF;

static_assert(kCommandMotorOffset + kMotorSlots * kCommandMotorStride == kCommandBmsOffset);
static_assert(kCommandCrcOffset + 4 == kCommandSize);
static_assert(kStateWirelessOffset + kRemoteSize + 4 == kStateCrcOffset);
static_assert(kStateCrcOffset + 4 <= kStateSizeShort);

}  // namespace aprl::go1
