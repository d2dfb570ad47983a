// File-backed flash; see file_flash.hpp.
#include "coopnav/bootloader/posix/file_flash.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>

#include "coopnav/shared/boot_image.hpp"

namespace coopnav::bootloader::posix {
namespace {

bool in_range(std::uint32_t offset, std::uint32_t size) noexcept {
  return offset <= boot::kRegionSize && size <= boot::kRegionSize - offset;
}

bool write_all(int fd, const std::uint8_t* data, std::uint32_t size, std::uint32_t offset) noexcept {
  while (size > 0) {
    const ssize_t n = ::pwrite(fd, data, size, static_cast<off_t>(offset));
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::uint32_t>(n);
    offset += static_cast<std::uint32_t>(n);
  }
  return true;
}

}  // namespace

FileFlash::~FileFlash() {
  if (fd_ >= 0) ::close(fd_);
}

bool FileFlash::open(const std::string& path) noexcept {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) return false;
  struct stat info {};
  if (::fstat(fd_, &info) != 0) return false;
  if (info.st_size != static_cast<off_t>(boot::kRegionSize)) {
    if (::ftruncate(fd_, 0) != 0) return false;
    std::uint8_t erased[1024];
    std::memset(erased, 0xFF, sizeof(erased));
    for (std::uint32_t offset = 0; offset < boot::kRegionSize; offset += sizeof(erased)) {
      if (!write_all(fd_, erased, sizeof(erased), offset)) return false;
    }
  }
  return true;
}

std::uint32_t FileFlash::size() const noexcept { return boot::kRegionSize; }
std::uint32_t FileFlash::page_size() const noexcept { return boot::kFlashPageSize; }

FlashStatus FileFlash::read(std::uint32_t offset, std::uint8_t* out, std::uint32_t size) const noexcept {
  if (!in_range(offset, size)) return FlashStatus::kOutOfRange;
  std::uint32_t done = 0;
  while (done < size) {
    const ssize_t n = ::pread(fd_, out + done, size - done, static_cast<off_t>(offset + done));
    if (n <= 0) return FlashStatus::kIoError;
    done += static_cast<std::uint32_t>(n);
  }
  return FlashStatus::kOk;
}

FlashStatus FileFlash::erase_page(std::uint32_t page_index) noexcept {
  const std::uint32_t offset = page_index * boot::kFlashPageSize;
  if (!in_range(offset, boot::kFlashPageSize) || page_index >= boot::kRegionSize / boot::kFlashPageSize) {
    return FlashStatus::kOutOfRange;
  }
  std::uint8_t erased[boot::kFlashPageSize];
  std::memset(erased, 0xFF, sizeof(erased));
  return write_all(fd_, erased, sizeof(erased), offset) ? FlashStatus::kOk : FlashStatus::kIoError;
}

FlashStatus FileFlash::program(std::uint32_t offset, const std::uint8_t* data, std::uint32_t size) noexcept {
  if (!in_range(offset, size) || (offset & 1u) != 0 || (size & 1u) != 0) return FlashStatus::kOutOfRange;
  std::uint8_t current[256];
  for (std::uint32_t done = 0; done < size;) {
    const std::uint32_t chunk =
        size - done < sizeof(current) ? size - done : static_cast<std::uint32_t>(sizeof(current));
    if (read(offset + done, current, chunk) != FlashStatus::kOk) return FlashStatus::kIoError;
    for (std::uint32_t i = 0; i < chunk; ++i) {
      if (current[i] != 0xFF) return FlashStatus::kNotErased;
    }
    if (!write_all(fd_, data + done, chunk, offset + done)) return FlashStatus::kIoError;
    done += chunk;
  }
  return FlashStatus::kOk;
}

}  // namespace coopnav::bootloader::posix
