#include "aprl/core/checksum.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "aprl/core/random.h"

namespace aprl {
namespace {

const std::string kCheck = "123456789";

// A bit-at-a-time CRC-32C straight from the definition, as the independent reference for the fast paths.
uint32_t BitwiseCrc32c(const std::vector<unsigned char>& bytes) {
  uint32_t crc = 0xFFFFFFFFu;
  for (const unsigned char b : bytes) {
    crc ^= b;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ ((crc & 1u) ? 0x82F63B78u : 0u);
  }
  return ~crc;
}

std::vector<unsigned char> RandomBytes(int n, uint64_t seed) {
  Rng rng(seed, "checksum_test");
  std::vector<unsigned char> bytes(n);
  for (auto& b : bytes) b = static_cast<unsigned char>(rng.NextU64());
  return bytes;
}

TEST(Crc32cTest, StandardCheckValue) {
  EXPECT_EQ(crc32c::Value(kCheck.data(), kCheck.size()), 0xE3069283u);
  EXPECT_EQ(crc32c::UpdatePortable(0, kCheck.data(), kCheck.size()), 0xE3069283u);
}

TEST(Crc32cTest, EmptyInputIsZero) {
  EXPECT_EQ(crc32c::Value(nullptr, 0), 0u);
  EXPECT_EQ(crc32c::UpdatePortable(0, nullptr, 0), 0u);
  EXPECT_EQ(crc32c::Update(0xE3069283u, nullptr, 0), 0xE3069283u);
}

// Published vectors (RFC 3720, appendix B.4: iSCSI uses CRC-32C).
TEST(Crc32cTest, Rfc3720Vectors) {
  const std::vector<unsigned char> zeros(32, 0x00), ones(32, 0xFF);
  std::vector<unsigned char> increasing(32), decreasing(32);
  for (int i = 0; i < 32; ++i) {
    increasing[i] = static_cast<unsigned char>(i);
    decreasing[i] = static_cast<unsigned char>(31 - i);
  }
  for (const auto update : {&crc32c::Update, &crc32c::UpdatePortable}) {
    EXPECT_EQ(update(0, zeros.data(), 32), 0x8A9136AAu);
    EXPECT_EQ(update(0, ones.data(), 32), 0x62A8AB43u);
    EXPECT_EQ(update(0, increasing.data(), 32), 0x46DD794Eu);
    EXPECT_EQ(update(0, decreasing.data(), 32), 0x113FDB5Cu);
  }
}

TEST(Crc32cTest, FastPathsMatchBitwiseDefinitionForEveryLength) {
  const std::vector<unsigned char> bytes = RandomBytes(300, 1);
  for (size_t n = 0; n <= bytes.size(); ++n) {
    const std::vector<unsigned char> prefix(bytes.begin(), bytes.begin() + n);
    const uint32_t expected = BitwiseCrc32c(prefix);
    ASSERT_EQ(crc32c::UpdatePortable(0, prefix.data(), n), expected) << "length " << n;
    ASSERT_EQ(crc32c::Update(0, prefix.data(), n), expected) << "length " << n;
  }
}

TEST(Crc32cTest, UnalignedStartGivesSameValue) {
  const std::vector<unsigned char> bytes = RandomBytes(1000, 2);
  for (size_t start = 0; start < 8; ++start) {
    const std::vector<unsigned char> tail(bytes.begin() + start, bytes.end());
    const uint32_t expected = BitwiseCrc32c(tail);
    EXPECT_EQ(crc32c::Update(0, bytes.data() + start, bytes.size() - start), expected);
    EXPECT_EQ(crc32c::UpdatePortable(0, bytes.data() + start, bytes.size() - start), expected);
  }
}

TEST(Crc32cTest, IncrementalUpdateEqualsOneShot) {
  const std::vector<unsigned char> bytes = RandomBytes(4096 + 13, 3);
  const uint32_t whole = crc32c::Value(bytes.data(), bytes.size());
  for (const size_t split :
       {size_t{0}, size_t{1}, size_t{7}, size_t{8}, size_t{9}, size_t{2048}, bytes.size()}) {
    const uint32_t first = crc32c::Update(0, bytes.data(), split);
    EXPECT_EQ(crc32c::Update(first, bytes.data() + split, bytes.size() - split), whole) << "split " << split;
    const uint32_t first_portable = crc32c::UpdatePortable(0, bytes.data(), split);
    EXPECT_EQ(crc32c::UpdatePortable(first_portable, bytes.data() + split, bytes.size() - split), whole);
  }
  // Many small pieces, mixing both paths: they must agree on the intermediate value.
  uint32_t crc = 0;
  for (size_t i = 0; i < bytes.size(); i += 5) {
    const size_t n = std::min<size_t>(5, bytes.size() - i);
    crc = (i % 2 == 0) ? crc32c::Update(crc, bytes.data() + i, n)
                       : crc32c::UpdatePortable(crc, bytes.data() + i, n);
  }
  EXPECT_EQ(crc, whole);
}

TEST(Crc32cTest, SpanOverloadAndSingleBitSensitivity) {
  std::vector<std::byte> bytes(64, std::byte{0x5A});
  const uint32_t before = crc32c::Value(bytes);
  EXPECT_EQ(before, crc32c::Value(bytes.data(), bytes.size()));
  for (size_t i = 0; i < bytes.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      bytes[i] ^= std::byte{static_cast<unsigned char>(1u << bit)};
      ASSERT_NE(crc32c::Value(bytes), before) << "byte " << i << " bit " << bit;
      bytes[i] ^= std::byte{static_cast<unsigned char>(1u << bit)};
    }
  }
}

}  // namespace
}  // namespace aprl
