// Image files for `coopnav flash`: binary and ELF loading, and every refusal
// made before anything on the board is erased.
#include <CppUTest/TestHarness.h>

#include <cstring>

#include "boot_test_support.hpp"
#include "coopnav/boot/app_image.hpp"

using namespace coopnav;

namespace {

void put32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) { std::memcpy(b.data() + at, &v, 4); }
void put16(std::vector<std::uint8_t>& b, std::size_t at, std::uint16_t v) { std::memcpy(b.data() + at, &v, 2); }

// A minimal ELF32 ARM executable with one PT_LOAD of `payload` at `paddr`.
std::vector<std::uint8_t> make_elf(const std::vector<std::uint8_t>& payload, std::uint32_t paddr) {
  std::vector<std::uint8_t> elf(52 + 32, 0);
  elf[0] = 0x7F, elf[1] = 'E', elf[2] = 'L', elf[3] = 'F', elf[4] = 1, elf[5] = 1, elf[6] = 1;
  put16(elf, 16, 2);                                       // ET_EXEC
  put16(elf, 18, 40);                                      // EM_ARM
  put32(elf, 28, 52);                                      // e_phoff
  put16(elf, 42, 32);                                      // e_phentsize
  put16(elf, 44, 1);                                       // e_phnum
  put32(elf, 52, 1);                                       // PT_LOAD
  put32(elf, 56, static_cast<std::uint32_t>(elf.size()));  // p_offset
  put32(elf, 60, paddr);                                   // p_vaddr
  put32(elf, 64, paddr);                                   // p_paddr
  put32(elf, 68, static_cast<std::uint32_t>(payload.size()));
  put32(elf, 72, static_cast<std::uint32_t>(payload.size()));
  const std::size_t header = elf.size();
  elf.resize(header + payload.size());
  std::memcpy(elf.data() + header, payload.data(), payload.size());
  return elf;
}

}  // namespace

TEST_GROUP(AppImage){};

TEST(AppImage, BinaryWithIdentityIsAccepted) {
  const auto image = boot::parse_image(test::make_test_image(boot::kBoardWheel, 1, 2, 4000), "x.bin");
  CHECK_TRUE(image.has_identity);
  LONGS_EQUAL(boot::kAppBaseAddress, image.load_address);
  STRCMP_EQUAL("", boot::check_image(image, boot::kBoardWheel).c_str());
}

TEST(AppImage, ElfIsLoadedByPhysicalAddress) {
  const auto payload = test::make_test_image(boot::kBoardPanTilt, 1, 0, 3000);
  const auto image = boot::parse_image(make_elf(payload, boot::kAppBaseAddress), "x.elf");
  CHECK_TRUE(image.from_elf);
  CHECK_TRUE(image.bytes == payload);
  STRCMP_EQUAL("", boot::check_image(image, boot::kBoardPanTilt).c_str());
}

TEST(AppImage, WrongBoardTypeIsRefusedWithTheReason) {
  const auto image = boot::parse_image(test::make_test_image(boot::kBoardPanTilt, 1, 0, 3000), "x.bin");
  STRCMP_CONTAINS("for a pan-tilt board, the node is a wheel board",
                  boot::check_image(image, boot::kBoardWheel).c_str());
}

TEST(AppImage, TooLargeIsRefused) {
  const auto image = boot::parse_image(test::make_test_image(boot::kBoardWheel, 1, 0, boot::kAppCapacity + 1), "x.bin");
  STRCMP_CONTAINS("more than the 55296 bytes", boot::check_image(image, boot::kBoardWheel).c_str());
}

TEST(AppImage, LinkedAtTheWrongAddressIsRefused) {
  // An ELF linked at the flash start (a bootloader or SWD image).
  const auto elf =
      boot::parse_image(make_elf(test::make_test_image(boot::kBoardWheel, 1, 0, 3000), 0x0800'0000u), "x.elf");
  STRCMP_CONTAINS("linked at 0x08000000", boot::check_image(elf, boot::kBoardWheel).c_str());
  // A binary whose reset vector points outside the application (linked for 0x08000000).
  auto bytes = test::make_test_image(boot::kBoardWheel, 1, 0, 3000);
  put32(bytes, 4, 0x0800'0101u);
  STRCMP_CONTAINS("vector table", boot::check_image(boot::parse_image(bytes, "x.bin"), boot::kBoardWheel).c_str());
}

TEST(AppImage, ImageWithoutIdentityIsRefused) {
  auto bytes = test::make_test_image(boot::kBoardWheel, 1, 0, 3000);
  std::memset(bytes.data() + 0x130, 0, sizeof(boot::AppIdentity));
  STRCMP_CONTAINS("no coopnav identity",
                  boot::check_image(boot::parse_image(bytes, "x.bin"), boot::kBoardWheel).c_str());
}
