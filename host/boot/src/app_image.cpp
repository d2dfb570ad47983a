// Application image files; see app_image.hpp.
#include "coopnav/boot/app_image.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace coopnav::boot {
namespace {

std::uint32_t le32(const std::vector<std::uint8_t>& b, std::size_t at) {
  if (at + 4 > b.size()) throw std::runtime_error("truncated");
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

std::uint16_t le16(const std::vector<std::uint8_t>& b, std::size_t at) {
  if (at + 2 > b.size()) throw std::runtime_error("truncated");
  return static_cast<std::uint16_t>(b[at] | b[at + 1] << 8);
}

std::string hex(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%08X", static_cast<unsigned>(value));
  return text;
}

// The loadable bytes of an ELF32 little-endian executable, by physical address.
AppImage parse_elf(const std::vector<std::uint8_t>& file, const std::string& name) {
  if (file.size() < 52 || file[4] != 1 || file[5] != 1) {
    throw std::runtime_error(name + ": not a 32-bit little-endian ELF file (the boards are Cortex-M3)");
  }
  const std::uint32_t phoff = le32(file, 28);
  const std::uint16_t phentsize = le16(file, 42);
  const std::uint16_t phnum = le16(file, 44);
  struct Segment {
    std::uint32_t paddr, offset, filesz;
  };
  std::vector<Segment> segments;
  for (std::uint16_t i = 0; i < phnum; ++i) {
    const std::size_t at = phoff + static_cast<std::size_t>(i) * phentsize;
    if (le32(file, at) != 1) continue;  // PT_LOAD only
    const Segment s{le32(file, at + 12), le32(file, at + 4), le32(file, at + 16)};
    if (s.filesz == 0) continue;
    if (static_cast<std::uint64_t>(s.offset) + s.filesz > file.size()) {
      throw std::runtime_error(name + ": an ELF segment runs past the end of the file");
    }
    segments.push_back(s);
  }
  if (segments.empty()) throw std::runtime_error(name + ": the ELF file has no loadable bytes");
  std::sort(segments.begin(), segments.end(), [](const Segment& a, const Segment& b) { return a.paddr < b.paddr; });
  AppImage image;
  image.from_elf = true;
  image.load_address = segments.front().paddr;
  const std::uint64_t end = static_cast<std::uint64_t>(segments.back().paddr) + segments.back().filesz;
  if (end - image.load_address > 16u * 1024u * 1024u) {
    throw std::runtime_error(name + ": the ELF's loadable segments span more than 16 MiB (" + hex(image.load_address) +
                             " ..): not a board image");
  }
  image.bytes.assign(static_cast<std::size_t>(end - image.load_address), 0xFF);
  for (const Segment& s : segments) {
    std::memcpy(image.bytes.data() + (s.paddr - image.load_address), file.data() + s.offset, s.filesz);
  }
  return image;
}

}  // namespace

const char* board_type_name(std::uint8_t board_type) noexcept {
  switch (board_type) {
    case kBoardWheel: return "wheel";
    case kBoardPanTilt: return "pan-tilt";
    default: return "unknown";
  }
}

AppImage parse_image(const std::vector<std::uint8_t>& file, const std::string& name) {
  AppImage image;
  if (file.size() >= 4 && file[0] == 0x7F && file[1] == 'E' && file[2] == 'L' && file[3] == 'F') {
    try {
      image = parse_elf(file, name);
    } catch (const std::runtime_error& error) {
      if (std::string(error.what()) == "truncated") throw std::runtime_error(name + ": truncated ELF file");
      throw;
    }
  } else {
    image.bytes = file;
    image.load_address = kAppBaseAddress;
  }
  image.has_identity = find_identity(image.bytes.data(), image.bytes.size(), image.identity);
  return image;
}

AppImage load_image(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the image file");
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_image(file, path);
}

std::string check_image(const AppImage& image, std::uint8_t board_type) {
  if (image.bytes.empty()) return "the image is empty";
  if (image.load_address != kAppBaseAddress) {
    return "the image is linked at " + hex(image.load_address) + ", not at the application base " +
           hex(kAppBaseAddress) + " (is it a bootloader or an SWD image?)";
  }
  if (image.bytes.size() > kAppCapacity) {
    return "the image has " + std::to_string(image.bytes.size()) + " bytes, more than the " +
           std::to_string(kAppCapacity) + " bytes of the application area";
  }
  if (image.bytes.size() < 8 || !vector_table_plausible(le32(image.bytes, 0), le32(image.bytes, 4),
                                                        static_cast<std::uint32_t>(image.bytes.size()))) {
    return "the image does not start with a vector table linked at " + hex(kAppBaseAddress) +
           " (initial stack pointer in RAM, reset handler inside the image)";
  }
  if (!image.has_identity) return "the image has no coopnav identity record (not a coopnav board application)";
  if (image.identity.board_type != board_type) {
    return std::string("the image is for a ") + board_type_name(image.identity.board_type) + " board, the node is a " +
           board_type_name(board_type) + " board";
  }
  return {};
}

}  // namespace coopnav::boot
