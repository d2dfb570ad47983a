// The application's bootloader hooks on the STM32F103; see app_service.hpp.
#include "app_service.hpp"

#include <cstring>

#include "coopnav/shared/boot_image.hpp"

namespace coopnav::stm32f1 {
namespace {

constexpr std::uintptr_t kRamFlagAddress = boot::kRamBaseAddress + boot::kRamSize - 16;
constexpr std::uint32_t kEnterBootloaderMagic = 0xB007'10ADu;  // as firmware/bootloader/stm32f1/src/boot_main.cpp

}  // namespace

firmware::ServiceIdentity app_service_identity(const boot::AppIdentity& linked,
                                               firmware::ConfigPageState state) noexcept {
  firmware::ServiceIdentity identity;
  identity.board_type = linked.board_type;
  identity.firmware_major = linked.firmware_major;
  identity.firmware_minor = linked.firmware_minor;
  identity.git_hash = linked.git_hash;
  identity.config_state = state;
  boot::MetadataRecord record;
  std::memcpy(&record, reinterpret_cast<const void*>(boot::kAppBaseAddress + boot::kMetadataOffset), sizeof(record));
  identity.app_length = boot::metadata_well_formed(record) ? record.length : 0;
  return identity;
}

void reset_for(firmware::ServiceRequest request) noexcept {
  *reinterpret_cast<volatile std::uint32_t*>(kRamFlagAddress) =
      request == firmware::ServiceRequest::kEnterBootloader ? kEnterBootloaderMagic : 0u;
  __asm volatile("dsb" ::: "memory");
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED0Cu) = 0x05FA'0004u;  // SCB_AIRCR: SYSRESETREQ
  for (;;) {
  }
}

}  // namespace coopnav::stm32f1
