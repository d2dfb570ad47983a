// coopnav/shared/crc32.hpp — CRC-32 (IEEE 802.3, reflected, polynomial
// 0xEDB88320, init and final XOR 0xFFFFFFFF; the zlib/PNG CRC).
//
// Bitwise, no table: 0 bytes of RAM or flash for a table, O(8·n) per call.
// noexcept, no heap; real-time safe for small n (it protects configuration
// records, which are read at start-up).
#pragma once

#include <cstddef>
#include <cstdint>

namespace coopnav {

// CRC of `size` bytes at `data`; chain by passing the previous result as `crc`
// (start with 0).
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0) noexcept;

}  // namespace coopnav
