// File-backed configuration page; see file_config_store.hpp.
#include "coopnav/bootloader/posix/file_config_store.hpp"

#include <fcntl.h>
#include <unistd.h>

namespace coopnav::bootloader::posix {

using firmware::hal::ConfigStoreStatus;

ConfigStoreStatus FileConfigStore::read(std::uint8_t* out, std::size_t size) const noexcept {
  if (size > capacity()) return ConfigStoreStatus::kTooLarge;
  const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return ConfigStoreStatus::kEmpty;
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, out + done, size - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (done == 0) return ConfigStoreStatus::kEmpty;
  for (std::size_t i = done; i < size; ++i) out[i] = 0xFF;  // a short file reads as erased flash
  return ConfigStoreStatus::kOk;
}

ConfigStoreStatus FileConfigStore::write(const std::uint8_t* data, std::size_t size) noexcept {
  if (size > capacity()) return ConfigStoreStatus::kTooLarge;
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return ConfigStoreStatus::kIoError;
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return done == size ? ConfigStoreStatus::kOk : ConfigStoreStatus::kIoError;
}

}  // namespace coopnav::bootloader::posix
