// `aprl robot --probe`'s listening against the emulated Go1 on loopback: both state layouts, corrupted
// packets and a robot that is not there.
#include "aprl/robot/go1/go1_probe.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aprl/robot/go1/go1_emulator.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;

ProbeReport ProbeEmulator(size_t state_size, double corrupt = 0) {
  EmulatorSettings e;
  e.port = 0;
  e.sim.scene = std::string(APRL_SOURCE_DIR) + "/assets/go1/scene_flat.xml";
  e.state_size = state_size;
  e.faults.corrupt = corrupt;
  Go1Emulator emulator(e);
  emulator.Start();
  ProbeSettings p;
  p.robot_host = "127.0.0.1";
  p.robot_port = emulator.port();
  p.local_port = 0;
  p.seconds = 1.5;
  const ProbeReport report = ProbeGo1(p);
  // the probe only sent idle commands: nothing drove a motor
  EXPECT_TRUE(emulator.Damped());
  emulator.Stop();
  return report;
}

TEST(Go1ProbeTest, AHealthyRobotOfEitherLayoutGetsItsLayoutAsTheVerdict) {
  for (const size_t size : {go1::kStateSize, go1::kStateSizeShort}) {
    const ProbeReport r = ProbeEmulator(size);
    EXPECT_TRUE(r.ok()) << r.Text();
    ASSERT_TRUE(r.layout.has_value());
    EXPECT_EQ(*r.layout, size);
    EXPECT_GT(r.packets, 1000u);
    EXPECT_NEAR(r.tick_rate_hz, 1000, 50);
    EXPECT_EQ(r.stale, 0u);
    ASSERT_TRUE(r.last.has_value());
    EXPECT_THAT(r.Text(), HasSubstr("verdict: OK, the " + std::to_string(size) + "-byte state layout"));
    EXPECT_THAT(r.Text(), HasSubstr("FR thigh"));
  }
}

TEST(Go1ProbeTest, CorruptedPacketsAreNamedInTheVerdict) {
  const ProbeReport all = ProbeEmulator(go1::kStateSize, /*corrupt=*/1.0);
  EXPECT_FALSE(all.ok());
  EXPECT_FALSE(all.layout.has_value());
  EXPECT_THAT(all.Text(), HasSubstr("verdict: no valid state"));
  EXPECT_THAT(all.Text(), HasSubstr("bad CRC"));

  const ProbeReport some = ProbeEmulator(go1::kStateSize, /*corrupt=*/0.2);
  EXPECT_FALSE(some.ok());
  ASSERT_TRUE(some.layout.has_value());
  EXPECT_EQ(*some.layout, go1::kStateSize);
  EXPECT_THAT(some.Text(), HasSubstr("failed the 820-byte layout's checks"));
}

TEST(Go1ProbeTest, NoRobotSaysWhatToCheck) {
  ProbeSettings p;
  p.robot_host = "127.0.0.1";
  p.robot_port = 9;  // nobody serves it
  p.local_port = 0;
  p.seconds = 0.3;
  const ProbeReport r = ProbeGo1(p);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.packets, 0u);
  EXPECT_THAT(r.Text(), HasSubstr("nothing arrived from 127.0.0.1:9"));
}

}  // namespace
}  // namespace aprl
