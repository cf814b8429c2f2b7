// The CRC-32 of the Go1 link: the payload as little-endian 32-bit words, each fed most significant bit
// first through polynomial 0x04C11DB7 from 0xFFFFFFFF, no reflection and no final XOR. Commands carry it
// XORed and byte-rotated; states carry it plain.
#pragma once

#include <cstdint>
#include <span>

namespace aprl {

// The CRC of the whole 32-bit words of `bytes` (a trailing partial word is ignored, as on the robot). Each
// step shifts the register and then folds in the polynomial for a set data bit, as Unitree's SDK does.
uint32_t LinkCrc(std::span<const uint8_t> bytes);
// The 4 bytes a command carries at its CRC offset, for the CRC `crc` of its bytes 0..607.
uint32_t ScrambleCommandCrc(uint32_t crc);

}  // namespace aprl
