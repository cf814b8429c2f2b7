#include "aprl/robot/go1/packet_check.h"

#include "aprl/robot/go1/byte_io.h"
#include "aprl/robot/go1/link_crc.h"
#include "aprl/robot/go1/wire_format.h"

namespace aprl {
namespace {

uint32_t StoredCrc(std::span<const uint8_t> packet, const PacketShape& shape) {
  const uint32_t crc = LinkCrc(packet.first(shape.crc_bytes));
  return shape.scrambled ? ScrambleCommandCrc(crc) : crc;
}

}  // namespace

void PacketCounters::Count(PacketError error) {
  switch (error) {
    case PacketError::kNone:
      ++accepted;
      break;
    case PacketError::kWrongLength:
      ++wrong_length;
      break;
    case PacketError::kBadHeader:
      ++bad_header;
      break;
    case PacketError::kBadCrc:
      ++bad_crc;
      break;
  }
}

PacketError CheckPacket(std::span<const uint8_t> packet, const PacketShape& shape) {
  if (packet.size() != shape.size) return PacketError::kWrongLength;
  if (packet[0] != go1::kHead0 || packet[1] != go1::kHead1 ||
      packet[go1::kLevelFlagOffset] != go1::kLowLevelFlag) {
    return PacketError::kBadHeader;
  }
  if (GetLittleEndian<uint32_t>(packet, shape.crc_offset) != StoredCrc(packet, shape))
    return PacketError::kBadCrc;
  return PacketError::kNone;
}

void SealPacket(std::span<uint8_t> packet, const PacketShape& shape) {
  packet[0] = go1::kHead0;
  packet[1] = go1::kHead1;
  packet[go1::kLevelFlagOffset] = go1::kLowLevelFlag;
  packet[go1::kBandWidthOffset] = go1::kBandWidth[0];
  packet[go1::kBandWidthOffset + 1] = go1::kBandWidth[1];
  PutLittleEndian<uint32_t>(packet, shape.crc_offset, StoredCrc(packet, shape));
}

std::string PacketErrorName(PacketError error) {
  switch (error) {
    case PacketError::kNone:
      return "ok";
    case PacketError::kWrongLength:
      return "wrong length";
    case PacketError::kBadHeader:
      return "bad header";
    case PacketError::kBadCrc:
      return "bad CRC";
  }
  return "?";
}

}  // namespace aprl
