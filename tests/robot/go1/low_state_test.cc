#include "aprl/robot/go1/low_state.h"

#include <gtest/gtest.h>

#include "aprl/robot/go1/byte_io.h"
#include "aprl/robot/go1/link_crc.h"

namespace aprl {
namespace {

LowState Sample() {
  LowState s;
  s.imu.quaternion = {0.99f, 0.01f, -0.02f, 0.1f};
  s.imu.gyroscope = {0.1f, -0.2f, 0.3f};
  s.imu.accelerometer = {0.5f, 0.0f, 9.81f};
  s.imu.rpy = {0.02f, -0.04f, 0.2f};
  s.imu.temperature = 41;
  for (int m = 0; m < 12; ++m)
    s.motors[m] = {go1::kModeServo, 0.1f * m, -0.05f * m, 1.0f, 0.5f * m, int8_t(30 + m)};
  s.foot_force = {10, 200, -3, 380};
  s.foot_force_est = {1, 2, 3, 4};
  s.tick = 123456789;
  s.wireless[12] = 0x3F;  // part of ry
  return s;
}

void ExpectSame(const LowState& a, const LowState& b) {
  EXPECT_EQ(a.imu.quaternion, b.imu.quaternion);
  EXPECT_EQ(a.imu.gyroscope, b.imu.gyroscope);
  EXPECT_EQ(a.imu.accelerometer, b.imu.accelerometer);
  EXPECT_EQ(a.imu.rpy, b.imu.rpy);
  EXPECT_EQ(a.imu.temperature, b.imu.temperature);
  for (int m = 0; m < go1::kMotorSlots; ++m) {
    EXPECT_EQ(a.motors[m].mode, b.motors[m].mode);
    EXPECT_EQ(a.motors[m].q, b.motors[m].q);
    EXPECT_EQ(a.motors[m].dq, b.motors[m].dq);
    EXPECT_EQ(a.motors[m].ddq, b.motors[m].ddq);
    EXPECT_EQ(a.motors[m].tau_est, b.motors[m].tau_est);
    EXPECT_EQ(a.motors[m].temperature, b.motors[m].temperature);
  }
  EXPECT_EQ(a.foot_force, b.foot_force);
  EXPECT_EQ(a.foot_force_est, b.foot_force_est);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.wireless, b.wireless);
}

TEST(LowStateTest, RoundTripInBothSizes) {
  for (size_t size : {go1::kStateSize, go1::kStateSizeShort}) {
    const std::vector<uint8_t> packet = EncodeLowState(Sample(), size);
    ASSERT_EQ(packet.size(), size);
    PacketError error;
    const auto back = DecodeLowState(packet, &error, size);
    ASSERT_TRUE(back) << PacketErrorName(error);
    ExpectSame(*back, Sample());
  }
}

TEST(LowStateTest, FieldOffsetsAndPlainCrc) {
  const std::vector<uint8_t> p = EncodeLowState(Sample());
  EXPECT_FLOAT_EQ(GetLittleEndian<float>(p, 22), 0.99f);           // quaternion w
  EXPECT_FLOAT_EQ(GetLittleEndian<float>(p, 22 + 28 + 8), 9.81f);  // accelerometer z
  EXPECT_EQ(GetLittleEndian<int8_t>(p, 22 + 52), 41);
  EXPECT_FLOAT_EQ(GetLittleEndian<float>(p, 75 + 32 * 3 + 1), 0.3f);  // motor 3's q
  EXPECT_EQ(GetLittleEndian<uint32_t>(p, 803), LinkCrc(std::span(p).first(800)));
}

TEST(LowStateTest, RefusesShortLongCorruptedAndTheOtherSize) {
  const std::vector<uint8_t> good = EncodeLowState(Sample());
  PacketError error;
  EXPECT_FALSE(DecodeLowState(std::span(good).first(819), &error));
  EXPECT_EQ(error, PacketError::kWrongLength);
  EXPECT_FALSE(
      DecodeLowState(EncodeLowState(Sample(), go1::kStateSizeShort), &error));  // 807 where 820 is set
  EXPECT_EQ(error, PacketError::kWrongLength);
  EXPECT_FALSE(DecodeLowState({}, &error));
  EXPECT_EQ(error, PacketError::kWrongLength);
  for (size_t byte : {size_t{3}, size_t{100}, size_t{500}, size_t{799}, size_t{804}}) {
    std::vector<uint8_t> bad = good;
    bad[byte] ^= 0x80;
    EXPECT_FALSE(DecodeLowState(bad, &error)) << byte;
    EXPECT_EQ(error, PacketError::kBadCrc) << byte;
  }
  std::vector<uint8_t> bad = good;
  bad[0] = 0;
  EXPECT_FALSE(DecodeLowState(bad, &error));
  EXPECT_EQ(error, PacketError::kBadHeader);
  // bytes after the CRC (the 820-byte form's tail) are not covered
  bad = good;
  bad[815] ^= 0xFF;
  EXPECT_TRUE(DecodeLowState(bad, &error));
}

TEST(PacketCountersTest, CountsEachKind) {
  PacketCounters counters;
  for (PacketError e : {PacketError::kNone, PacketError::kBadCrc, PacketError::kBadCrc,
                        PacketError::kWrongLength, PacketError::kBadHeader, PacketError::kNone}) {
    counters.Count(e);
  }
  EXPECT_EQ(counters.accepted, 2u);
  EXPECT_EQ(counters.bad_crc, 2u);
  EXPECT_EQ(counters.wrong_length, 1u);
  EXPECT_EQ(counters.bad_header, 1u);
  EXPECT_EQ(counters.rejected(), 4u);
}

}  // namespace
}  // namespace aprl
