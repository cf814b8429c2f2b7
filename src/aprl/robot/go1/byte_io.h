// Little-endian reads and writes of the link's field types at byte offsets of a packet.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>

namespace aprl {

template <typename T>
void PutLittleEndian(std::span<uint8_t> packet, size_t offset, T value) {
  static_assert(std::endian::native == std::endian::little,
                "the link is little endian, like this host must be");
  std::memcpy(packet.data() + offset, &value, sizeof(T));
}

template <typename T>
T GetLittleEndian(std::span<const uint8_t> packet, size_t offset) {
  T value;
  std::memcpy(&value, packet.data() + offset, sizeof(T));
  return value;
}

}  // namespace aprl
