// In-memory HAL devices; see fake_hal.hpp.
#include "coopnav/firmware/fake/fake_hal.hpp"

#include <cmath>
#include <cstring>

namespace coopnav::firmware::fake {

void FakeMotorDriver::set_duty(float duty) noexcept {
  if (std::isnan(duty)) duty = 0.0F;
  duty_ = duty > 1.0F ? 1.0F : (duty < -1.0F ? -1.0F : duty);
  mode_ = hal::MotorMode::kDrive;
}

void FakeMotorDriver::brake() noexcept {
  duty_ = 0.0F;
  mode_ = hal::MotorMode::kBrake;
}

void FakeMotorDriver::coast() noexcept {
  duty_ = 0.0F;
  mode_ = hal::MotorMode::kCoast;
}

void FakeServoOutput::set_pulse_ns(std::size_t channel, std::uint32_t pulse_ns) noexcept {
  if (channel >= kChannels) return;
  pulse_ns_[channel] = pulse_ns;
  enabled_[channel] = true;
}

void FakeServoOutput::disable(std::size_t channel) noexcept {
  if (channel >= kChannels) return;
  enabled_[channel] = false;
}

hal::ConfigStoreStatus FakeConfigStore::read(std::uint8_t* out, std::size_t size) const noexcept {
  if (size > kCapacity) return hal::ConfigStoreStatus::kTooLarge;
  if (size_ == 0) return hal::ConfigStoreStatus::kEmpty;
  if (size > size_) return hal::ConfigStoreStatus::kIoError;
  std::memcpy(out, bytes_, size);
  return hal::ConfigStoreStatus::kOk;
}

hal::ConfigStoreStatus FakeConfigStore::write(const std::uint8_t* data, std::size_t size) noexcept {
  if (size > kCapacity) return hal::ConfigStoreStatus::kTooLarge;
  std::memcpy(bytes_, data, size);
  size_ = size;
  return hal::ConfigStoreStatus::kOk;
}

void FakeConfigStore::corrupt(std::size_t offset) noexcept {
  if (offset < size_) bytes_[offset] = static_cast<std::uint8_t>(bytes_[offset] ^ 0xFFu);
}

}  // namespace coopnav::firmware::fake
