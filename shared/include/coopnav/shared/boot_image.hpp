// coopnav/shared/boot_image.hpp — what the bootloader and the host's flash
// tool agree on about an application image: the flash layout of the STM32F103
// boards, the block size of the transfer, the identity record linked into
// every application image, and the metadata record the bootloader writes last.
//
// Layout (offsets from kAppBaseAddress; docs/firmware.md, "Bootloader"):
//   [0, kAppCapacity)                 application image (vector table first)
//   [kMetadataOffset, +kFlashPageSize) metadata page: one MetadataRecord
// The bootloader's own 8 KiB below kAppBaseAddress and the configuration page
// above the metadata page are outside this region.
//
// Everything here is constexpr or O(n) in the bytes looked at, noexcept,
// allocation free; find_identity() and metadata checks are start-up code.
#pragma once

#include <cstddef>
#include <cstdint>

namespace coopnav::boot {

inline constexpr std::uint32_t kFlashBaseAddress = 0x0800'0000u;
inline constexpr std::uint32_t kBootloaderSize = 8u * 1024u;
inline constexpr std::uint32_t kAppBaseAddress = kFlashBaseAddress + kBootloaderSize;  // 0x08002000
inline constexpr std::uint32_t kFlashPageSize = 1024u;
inline constexpr std::uint32_t kAppCapacity = 54u * 1024u;      // 0x08002000-0x0800F7FF
inline constexpr std::uint32_t kMetadataOffset = kAppCapacity;  // page 0x0800F800
inline constexpr std::uint32_t kRegionSize = kAppCapacity + kFlashPageSize;
inline constexpr std::uint32_t kRamBaseAddress = 0x2000'0000u;
inline constexpr std::uint32_t kRamSize = 20u * 1024u;

// Transfer: BOOT_DATA frames carry kBytesPerFrame image bytes after their
// sequence byte; kFramesPerBlock frames make a block closed by BOOT_BLOCK.
inline constexpr std::uint32_t kBytesPerFrame = 7;
inline constexpr std::uint32_t kFramesPerBlock = 32;
inline constexpr std::uint32_t kBlockSize = kBytesPerFrame * kFramesPerBlock;  // 224 B

// The image bytes of one transfer frame: the generated codec's byte0..byte6
// fields of BOOT_DATA (host to board) and BOOT_READ_DATA (board to host).
template <typename FrameMsg>
void set_frame_bytes(FrameMsg& msg, const std::uint8_t (&bytes)[kBytesPerFrame]) noexcept {
  msg.byte0 = bytes[0];
  msg.byte1 = bytes[1];
  msg.byte2 = bytes[2];
  msg.byte3 = bytes[3];
  msg.byte4 = bytes[4];
  msg.byte5 = bytes[5];
  msg.byte6 = bytes[6];
}
template <typename FrameMsg>
void get_frame_bytes(const FrameMsg& msg, std::uint8_t (&bytes)[kBytesPerFrame]) noexcept {
  bytes[0] = msg.byte0;
  bytes[1] = msg.byte1;
  bytes[2] = msg.byte2;
  bytes[3] = msg.byte3;
  bytes[4] = msg.byte4;
  bytes[5] = msg.byte5;
  bytes[6] = msg.byte6;
}

// The bootloader protocol version reported in BOOT_IDENTITY.
inline constexpr std::uint8_t kBootloaderVersion = 1;

// Board types, as the DBC's BootBoardType VAL_ table numbers them.
inline constexpr std::uint8_t kBoardUnknown = 0;
inline constexpr std::uint8_t kBoardWheel = 1;
inline constexpr std::uint8_t kBoardPanTilt = 2;

// Linked into every application image (4-byte aligned, anywhere in the
// image; the STM32 linker script puts it right after the vector table).
struct AppIdentity {
  static constexpr std::uint32_t kMagic0 = 0x4941'4E43u;  // "CNAI"
  static constexpr std::uint32_t kMagic1 = ~kMagic0;
  std::uint32_t magic0 = kMagic0;
  std::uint8_t board_type = kBoardUnknown;
  std::uint8_t firmware_major = 0;
  std::uint8_t firmware_minor = 0;
  std::uint8_t reserved = 0;
  std::uint32_t git_hash = 0;  // first 8 hex digits of the commit
  std::uint32_t magic1 = kMagic1;
};
static_assert(sizeof(AppIdentity) == 16);

// The first identity record in image[0, size) (4-byte aligned offsets).
// O(size). Returns false when there is none.
bool find_identity(const std::uint8_t* image, std::size_t size, AppIdentity& out) noexcept;

// Written last, after every block was written and read back and the whole
// image's CRC matched: the only thing that makes an application valid.
struct MetadataRecord {
  static constexpr std::uint32_t kMagic = 0x4D42'4E43u;  // "CNBM"
  std::uint32_t magic = kMagic;
  std::uint32_t length = 0;      // image bytes from kAppBaseAddress
  std::uint32_t image_crc = 0;   // coopnav::crc32 of those bytes
  AppIdentity identity{};        // copied from the image
  std::uint32_t record_crc = 0;  // crc32 of every byte above
};
static_assert(sizeof(MetadataRecord) == 32);

// crc32 of the record's bytes before record_crc.
std::uint32_t metadata_crc(const MetadataRecord& record) noexcept;
// Magic, record CRC and 0 < length <= kAppCapacity (the image CRC is checked
// against the flash by the bootloader).
bool metadata_well_formed(const MetadataRecord& record) noexcept;

// Words 0 and 1 of a Cortex-M vector table linked at kAppBaseAddress: the
// initial stack pointer inside RAM, the reset handler a Thumb address inside
// the image. False for erased (0xFFFFFFFF) or zero words.
bool vector_table_plausible(std::uint32_t initial_sp, std::uint32_t reset_handler, std::uint32_t length) noexcept;

}  // namespace coopnav::boot
