// Application validity; see app_check.hpp.
#include "coopnav/bootloader/app_check.hpp"

#include <cstring>

#include "coopnav/shared/crc32.hpp"

namespace coopnav::bootloader {

bool flash_crc(const Flash& flash, std::uint32_t offset, std::uint32_t size, std::uint32_t& crc) noexcept {
  std::uint8_t buffer[64];
  std::uint32_t value = 0;
  while (size > 0) {
    const std::uint32_t chunk = size < sizeof(buffer) ? size : static_cast<std::uint32_t>(sizeof(buffer));
    if (flash.read(offset, buffer, chunk) != FlashStatus::kOk) return false;
    value = crc32(buffer, chunk, value);
    offset += chunk;
    size -= chunk;
  }
  crc = value;
  return true;
}

AppCheck check_application(const Flash& flash) noexcept {
  AppCheck result;
  std::uint8_t bytes[sizeof(boot::MetadataRecord)];
  if (flash.read(boot::kMetadataOffset, bytes, sizeof(bytes)) != FlashStatus::kOk) return result;
  boot::MetadataRecord record;
  std::memcpy(&record, bytes, sizeof(record));
  if (!boot::metadata_well_formed(record)) return result;
  std::uint32_t crc = 0;
  if (!flash_crc(flash, 0, record.length, crc) || crc != record.image_crc) return result;
  result.valid = true;
  result.metadata = record;
  return result;
}

}  // namespace coopnav::bootloader
