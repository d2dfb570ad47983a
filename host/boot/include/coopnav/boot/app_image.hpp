// coopnav/boot/app_image.hpp — an application image file for `coopnav flash`:
// a raw binary (linked at boot::kAppBaseAddress) or an ELF32 ARM executable
// (its PT_LOAD segments, placed by physical address). check_image() states,
// before anything on the board is touched, why an image must not be flashed.
//
// Tool code (not real time): allocates, load_image() throws std::runtime_error
// for unreadable files. O(file size).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "coopnav/shared/boot_image.hpp"

namespace coopnav::boot {

struct AppImage {
  std::vector<std::uint8_t> bytes;  // from the image's first byte
  std::uint32_t load_address = 0;   // where bytes[0] is linked
  bool from_elf = false;
  bool has_identity = false;
  AppIdentity identity{};
};

// Reads an ELF (by its magic) or a binary (assumed at kAppBaseAddress).
AppImage load_image(const std::string& path);
// Parses an image already in memory (`name` for messages).
AppImage parse_image(const std::vector<std::uint8_t>& file, const std::string& name);

// Empty when the image may be flashed onto a board of `board_type`
// (kBoardWheel, kBoardPanTilt); otherwise the reason, one line.
std::string check_image(const AppImage& image, std::uint8_t board_type);

const char* board_type_name(std::uint8_t board_type) noexcept;

}  // namespace coopnav::boot
