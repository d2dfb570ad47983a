// The bootloader's image records; see boot_image.hpp.
#include "coopnav/shared/boot_image.hpp"

#include <cstring>

#include "coopnav/shared/crc32.hpp"

namespace coopnav::boot {

bool find_identity(const std::uint8_t* image, std::size_t size, AppIdentity& out) noexcept {
  if (image == nullptr || size < sizeof(AppIdentity)) return false;
  for (std::size_t offset = 0; offset + sizeof(AppIdentity) <= size; offset += 4) {
    AppIdentity candidate;
    std::memcpy(&candidate, image + offset, sizeof(candidate));
    if (candidate.magic0 == AppIdentity::kMagic0 && candidate.magic1 == AppIdentity::kMagic1) {
      out = candidate;
      return true;
    }
  }
  return false;
}

std::uint32_t metadata_crc(const MetadataRecord& record) noexcept {
  std::uint8_t bytes[sizeof(MetadataRecord)];
  std::memcpy(bytes, &record, sizeof(record));
  return crc32(bytes, sizeof(MetadataRecord) - sizeof(record.record_crc));
}

bool metadata_well_formed(const MetadataRecord& record) noexcept {
  return record.magic == MetadataRecord::kMagic && record.length > 0 && record.length <= kAppCapacity &&
         record.identity.magic0 == AppIdentity::kMagic0 && record.identity.magic1 == AppIdentity::kMagic1 &&
         metadata_crc(record) == record.record_crc;
}

bool vector_table_plausible(std::uint32_t initial_sp, std::uint32_t reset_handler, std::uint32_t length) noexcept {
  const bool sp_in_ram = initial_sp > kRamBaseAddress && initial_sp <= kRamBaseAddress + kRamSize;
  const bool thumb = (reset_handler & 1u) != 0;
  const std::uint32_t target = reset_handler & ~1u;
  const bool in_image = target >= kAppBaseAddress && target < kAppBaseAddress + length;
  return sp_in_ram && thumb && in_image;
}

}  // namespace coopnav::boot
