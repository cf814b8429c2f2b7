// The checks every received packet of the link goes through (length, header, CRC), and the counters of
// what was accepted and rejected. A rejected packet is counted, never trusted, never a crash.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace aprl {

enum class PacketError { kNone, kWrongLength, kBadHeader, kBadCrc };

struct PacketCounters {
  uint64_t accepted = 0;
  uint64_t wrong_length = 0;
  uint64_t bad_header = 0;
  uint64_t bad_crc = 0;

  void Count(PacketError error);
  uint64_t rejected() const { return wrong_length + bad_header + bad_crc; }
};

struct PacketShape {
  size_t size;        // exact length on the wire
  size_t crc_offset;  // where the CRC is stored
  size_t crc_bytes;   // bytes 0..crc_bytes-1 are covered
  bool scrambled;     // the command's XOR and byte rotation
};

// kNone when `packet` has the shape's length, the low-level header and a matching CRC.
PacketError CheckPacket(std::span<const uint8_t> packet, const PacketShape& shape);
// Writes the header and the CRC of `packet` (every other byte already in place).
void SealPacket(std::span<uint8_t> packet, const PacketShape& shape);
std::string PacketErrorName(PacketError error);

}  // namespace aprl
