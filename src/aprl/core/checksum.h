// CRC-32C (Castagnoli), the checksum that guards our binary files (replay buffer) against corruption.
// Hardware crc32 instruction where the build targets SSE4.2, slicing-by-8 tables everywhere else.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace aprl::crc32c {

// True when Update uses the SSE4.2 crc32 instruction (decided at compile time by -march).
#if defined(__SSE4_2__) && defined(__x86_64__)
inline constexpr bool kHardwareAccelerated = true;
#else
inline constexpr bool kHardwareAccelerated = false;
#endif

// The CRC of the bytes seen so far followed by data[0, n). Start a fresh checksum with crc = 0; feeding a
// buffer in pieces gives the same value as feeding it at once (the usual zlib-style convention).
uint32_t Update(uint32_t crc, const void* data, size_t n);

// The checksum of one whole buffer.
inline uint32_t Value(const void* data, size_t n) { return Update(0, data, n); }
inline uint32_t Value(std::span<const std::byte> bytes) { return Update(0, bytes.data(), bytes.size()); }

// The table-driven path, always compiled so that tests can check it against the hardware path.
uint32_t UpdatePortable(uint32_t crc, const void* data, size_t n);

}  // namespace aprl::crc32c
