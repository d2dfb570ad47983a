// CRC-32 (IEEE); see crc32.hpp.
#include "coopnav/shared/crc32.hpp"

namespace coopnav {

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) noexcept {
  constexpr std::uint32_t kPolynomial = 0xEDB88320u;
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) {
      const std::uint32_t mask = 0u - (crc & 1u);
      crc = (crc >> 1) ^ (kPolynomial & mask);
    }
  }
  return ~crc;
}

}  // namespace coopnav
