#include "aprl/robot/go1/low_command.h"

#include <gtest/gtest.h>

#include "aprl/robot/go1/byte_io.h"
#include "aprl/robot/go1/link_crc.h"

namespace aprl {
namespace {

LowCommand Sample() {
  LowCommand command;
  for (int m = 0; m < 12; ++m) {
    command.motors[m] = {go1::kModeServo, 0.1f * m - 0.5f, 0.0f, 1.5f - 0.25f * m, 20.0f, 1.0f};
  }
  command.wireless[2] = 0x10;
  return command;
}

TEST(LowCommandTest, LayoutOfTheWire) {
  const CommandPacket packet = EncodeLowCommand(Sample());
  EXPECT_EQ(packet.size(), 614u);
  EXPECT_EQ(packet[0], 0xFE);
  EXPECT_EQ(packet[1], 0xEF);
  EXPECT_EQ(packet[2], 0xFF);
  // motor 1 starts at 22 + 27: mode, q f32, dq f32, tau i16 (·256), Kp u16 (·32), Kd u16 (·16)
  const size_t m1 = 22 + 27;
  EXPECT_EQ(packet[m1], 0x0A);
  EXPECT_FLOAT_EQ(GetLittleEndian<float>(packet, m1 + 1), -0.4f);
  EXPECT_EQ(GetLittleEndian<int16_t>(packet, m1 + 9), 320);  // 1.25 N·m
  EXPECT_EQ(GetLittleEndian<uint16_t>(packet, m1 + 11), 640);
  EXPECT_EQ(GetLittleEndian<uint16_t>(packet, m1 + 13), 16);
  // an unused slot keeps the stop sentinels
  EXPECT_FLOAT_EQ(GetLittleEndian<float>(packet, 22 + 27 * 15 + 1), 2.146e9f);
  EXPECT_FLOAT_EQ(GetLittleEndian<float>(packet, 22 + 27 * 15 + 5), 16000.0f);
  EXPECT_EQ(packet[566 + 2], 0x10);
  const uint32_t crc = LinkCrc(std::span(packet).first(608));
  EXPECT_EQ(GetLittleEndian<uint32_t>(packet, 610), ScrambleCommandCrc(crc));
}

TEST(LowCommandTest, RoundTripWithinTheFixedPointStep) {
  const LowCommand sent = Sample();
  PacketError error;
  const auto received = DecodeLowCommand(EncodeLowCommand(sent), &error);
  ASSERT_TRUE(received) << PacketErrorName(error);
  for (int m = 0; m < go1::kMotorSlots; ++m) {
    EXPECT_EQ(received->motors[m].mode, sent.motors[m].mode);
    EXPECT_EQ(received->motors[m].q, sent.motors[m].q);
    EXPECT_EQ(received->motors[m].dq, sent.motors[m].dq);
    EXPECT_NEAR(received->motors[m].tau, sent.motors[m].tau, 0.5 / 256);
    EXPECT_NEAR(received->motors[m].kp, sent.motors[m].kp, 0.5 / 32);
    EXPECT_NEAR(received->motors[m].kd, sent.motors[m].kd, 0.5 / 16);
  }
  EXPECT_EQ(received->wireless, sent.wireless);
}

TEST(LowCommandTest, FixedPointSaturatesInsteadOfWrapping) {
  LowCommand command;
  command.motors[0] = {go1::kModeServo, 0, 0, 500.0f, -3.0f, 1e6f};
  PacketError error;
  const auto back = DecodeLowCommand(EncodeLowCommand(command), &error);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->motors[0].tau, 32767 / 256.0, 1e-6);
  EXPECT_EQ(back->motors[0].kp, 0.0f);
  EXPECT_NEAR(back->motors[0].kd, 65535 / 16.0, 1e-3);
}

TEST(LowCommandTest, RefusesShortLongAndCorruptedPackets) {
  const CommandPacket good = EncodeLowCommand(Sample());
  PacketError error;
  EXPECT_FALSE(DecodeLowCommand(std::span(good).first(613), &error));
  EXPECT_EQ(error, PacketError::kWrongLength);
  std::vector<uint8_t> longer(good.begin(), good.end());
  longer.push_back(0);
  EXPECT_FALSE(DecodeLowCommand(longer, &error));
  EXPECT_EQ(error, PacketError::kWrongLength);
  CommandPacket bad = good;
  bad[100] ^= 0x01;
  EXPECT_FALSE(DecodeLowCommand(bad, &error));
  EXPECT_EQ(error, PacketError::kBadCrc);
  bad = good;
  bad[2] = 0xEE;  // high level
  EXPECT_FALSE(DecodeLowCommand(bad, &error));
  EXPECT_EQ(error, PacketError::kBadHeader);
}

}  // namespace
}  // namespace aprl
