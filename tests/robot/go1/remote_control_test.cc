#include "aprl/robot/go1/remote_control.h"

#include <gtest/gtest.h>

#include <cmath>

#include "aprl/robot/go1/low_state.h"

namespace aprl {
namespace {

TEST(RemoteControlTest, BytesOfTheSticksAndButtons) {
  RemoteState r;
  r.buttons = kButtonL2 | kButtonA;
  r.ry = 0.75f;
  r.lx = -0.25f;
  const auto bytes = EncodeRemote(r);
  EXPECT_EQ(bytes[2], 0x20);  // L2: byte 2 bit 5
  EXPECT_EQ(bytes[3], 0x01);  // A: byte 3 bit 0
  const RemoteState back = DecodeRemote(bytes);
  EXPECT_EQ(back.buttons, r.buttons);
  EXPECT_EQ(back.ry, 0.75f);
  EXPECT_EQ(back.lx, -0.25f);
}

TEST(RemoteControlTest, TravelsInsideTheLowState) {
  RemoteState r;
  r.ry = 0.9f;
  LowState state;
  state.wireless = EncodeRemote(r);
  PacketError error;
  const auto decoded = DecodeLowState(EncodeLowState(state), &error);
  ASSERT_TRUE(decoded);
  EXPECT_TRUE(PauseRequested(DecodeRemote(decoded->wireless), RemoteSettings{}));
}

TEST(RemoteControlTest, PauseAboveHalfTheRightStick) {
  const RemoteSettings settings;
  RemoteState r;
  for (float ry : {0.0f, 0.5f, -0.9f, std::nanf("")}) {
    r.ry = ry;
    EXPECT_FALSE(PauseRequested(r, settings)) << ry;
  }
  r.ry = 0.51f;
  EXPECT_TRUE(PauseRequested(r, settings));
}

TEST(RemoteControlTest, EmergencyStopNeedsTheWholeCombination) {
  const RemoteSettings settings;  // L2 + B
  RemoteState r;
  r.buttons = kButtonL2;
  EXPECT_FALSE(EmergencyStopRequested(r, settings));
  r.buttons = kButtonL2 | kButtonB | kButtonUp;
  EXPECT_TRUE(EmergencyStopRequested(r, settings));
  RemoteSettings none;
  none.emergency_stop = 0;
  EXPECT_FALSE(EmergencyStopRequested(r, none));
}

}  // namespace
}  // namespace aprl
