// CRC-32 (IEEE): the standard check value and chaining.
#include <CppUTest/TestHarness.h>

#include <cstdint>

#include "coopnav/shared/crc32.hpp"

TEST_GROUP(Crc32){};

TEST(Crc32, MatchesTheStandardCheckValue) {
  const std::uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  UNSIGNED_LONGS_EQUAL(0xCBF43926u, coopnav::crc32(text, sizeof(text)));
}

TEST(Crc32, ChainsAcrossBuffers) {
  const std::uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  const std::uint32_t first = coopnav::crc32(text, 4);
  UNSIGNED_LONGS_EQUAL(0xCBF43926u, coopnav::crc32(text + 4, 5, first));
}

TEST(Crc32, DetectsASingleBitFlip) {
  std::uint8_t data[16] = {};
  const std::uint32_t clean = coopnav::crc32(data, sizeof(data));
  data[7] = 0x10;
  CHECK(clean != coopnav::crc32(data, sizeof(data)));
}
