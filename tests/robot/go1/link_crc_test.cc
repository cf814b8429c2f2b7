#include "aprl/robot/go1/link_crc.h"

#include <gtest/gtest.h>

#include <array>
#include <numeric>

namespace aprl {
namespace {

// Vectors computed by polynomial long division over GF(2) (an independent method that reproduces the
// CRC-32/MPEG-2 check value 0x0376E6E7 of "123456789"): the link's CRC is CRC-32/MPEG-2 of each
// little-endian word's bytes taken most significant first.
TEST(LinkCrcTest, HandComputedVectors) {
  const std::array<uint8_t, 8> digits = {'4', '3', '2', '1', '8', '7', '6', '5'};  // feeds "12345678"
  EXPECT_EQ(LinkCrc(digits), 0x49E3C2FBu);
  const std::array<uint8_t, 4> zero = {0, 0, 0, 0};
  EXPECT_EQ(LinkCrc(zero), 0xC704DD7Bu);
  const std::array<uint8_t, 4> one = {1, 0, 0, 0};
  EXPECT_EQ(LinkCrc(one), 0xC3C5C0CCu);
  std::array<uint8_t, 16> counting;
  std::iota(counting.begin(), counting.end(), 0);
  EXPECT_EQ(LinkCrc(counting), 0x081B46CAu);
}

TEST(LinkCrcTest, EmptyIsTheInitialValueAndPartialWordsAreIgnored) {
  EXPECT_EQ(LinkCrc({}), 0xFFFFFFFFu);
  const std::array<uint8_t, 7> seven = {'4', '3', '2', '1', 9, 9, 9};
  const std::array<uint8_t, 4> four = {'4', '3', '2', '1'};
  EXPECT_EQ(LinkCrc(seven), LinkCrc(four));
}

TEST(LinkCrcTest, CommandScrambleXorsThenRotatesTheBytes) {
  EXPECT_EQ(ScrambleCommandCrc(0x081B46CAu), 0x14E5D1FFu);  // 0x081B46CA ^ 0xEDCAB9DE = 0xE5D1FF14
  EXPECT_EQ(ScrambleCommandCrc(0xEDCAB9DEu), 0u);
}

}  // namespace
}  // namespace aprl
