// coopnav/bootloader/app_check.hpp — is there a valid application? Only when
// the metadata record (written last) is well formed and the CRC-32 of the
// image bytes it names matches; a flash cut at any byte of an update leaves
// either an erased/half-written metadata page or an image whose CRC differs.
//
// O(image length) flash reads, stack only (a 64-byte buffer). Start-up code.
#pragma once

#include <cstdint>

#include "coopnav/bootloader/flash.hpp"
#include "coopnav/shared/boot_image.hpp"

namespace coopnav::bootloader {

struct AppCheck {
  bool valid = false;
  boot::MetadataRecord metadata{};  // meaningful only when valid
};

AppCheck check_application(const Flash& flash) noexcept;

// crc32 of flash[offset, offset + size); false on a read error.
bool flash_crc(const Flash& flash, std::uint32_t offset, std::uint32_t size, std::uint32_t& crc) noexcept;

}  // namespace coopnav::bootloader
