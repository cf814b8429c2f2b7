#include "aprl/robot/go1/link_crc.h"

#include "aprl/robot/go1/wire_format.h"

namespace aprl {

uint32_t LinkCrc(std::span<const uint8_t> bytes) {
  uint32_t crc = go1::kCrcInit;
  for (size_t i = 0; i + 4 <= bytes.size(); i += 4) {
    const uint32_t word = uint32_t{bytes[i]} | uint32_t{bytes[i + 1]} << 8 | uint32_t{bytes[i + 2]} << 16 |
                          uint32_t{bytes[i + 3]} << 24;
    for (int bit = 31; bit >= 0; --bit) {
      const bool top = (crc & 0x80000000u) != 0;
      crc <<= 1;
      if (top) crc ^= go1::kCrcPolynomial;
      if ((word >> bit) & 1u) crc ^= go1::kCrcPolynomial;
    }
  }
  return crc;
}

uint32_t ScrambleCommandCrc(uint32_t crc) {
  const uint32_t x = crc ^ go1::kCommandCrcXor;
  // little-endian bytes b0 b1 b2 b3 written as b1 b2 b3 b0
  const uint8_t b0 = x & 0xFF, b1 = (x >> 8) & 0xFF, b2 = (x >> 16) & 0xFF, b3 = (x >> 24) & 0xFF;
  return uint32_t{b1} | uint32_t{b2} << 8 | uint32_t{b3} << 16 | uint32_t{b0} << 24;
}

}  // namespace aprl
