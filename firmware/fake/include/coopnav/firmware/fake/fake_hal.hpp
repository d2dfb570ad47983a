// coopnav/firmware/fake/fake_hal.hpp — in-memory motor driver, encoder
// counter, servo outputs, watchdog and configuration store. Each records what
// the core did and lets the test set what the hardware would report.
//
// Memory: inline, no heap (FakeConfigStore: kCapacity bytes). Every call is
// O(1) (the store O(size)), noexcept, real-time safe. Single-threaded.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/firmware/hal/config_store.hpp"
#include "coopnav/firmware/hal/encoder_counter.hpp"
#include "coopnav/firmware/hal/motor_driver.hpp"
#include "coopnav/firmware/hal/servo_output.hpp"
#include "coopnav/firmware/hal/watchdog.hpp"

namespace coopnav::firmware::fake {

class FakeMotorDriver final : public hal::MotorDriver {
 public:
  void set_duty(float duty) noexcept override;
  void brake() noexcept override;
  void coast() noexcept override;
  bool over_current() const noexcept override { return over_current_; }

  void set_over_current(bool active) noexcept { over_current_ = active; }
  hal::MotorMode mode() const noexcept { return mode_; }
  // Duty applied now: the last set_duty() in kDrive, 0 otherwise.
  float applied_duty() const noexcept { return mode_ == hal::MotorMode::kDrive ? duty_ : 0.0F; }

 private:
  float duty_ = 0.0F;
  hal::MotorMode mode_ = hal::MotorMode::kCoast;
  bool over_current_ = false;
};

class FakeEncoderCounter final : public hal::EncoderCounter {
 public:
  std::uint16_t count() const noexcept override { return raw_; }
  void set_count(std::uint16_t raw) noexcept { raw_ = raw; }
  // Moves the counter by `counts` (wrapping modulo 2^16 as the hardware does).
  void advance(std::int32_t counts) noexcept {
    raw_ = static_cast<std::uint16_t>(raw_ + static_cast<std::uint32_t>(counts));
  }

 private:
  std::uint16_t raw_ = 0;
};

class FakeServoOutput final : public hal::ServoOutput {
 public:
  void set_pulse_ns(std::size_t channel, std::uint32_t pulse_ns) noexcept override;
  void disable(std::size_t channel) noexcept override;

  bool enabled(std::size_t channel) const noexcept { return channel < kChannels && enabled_[channel]; }
  std::uint32_t pulse_ns(std::size_t channel) const noexcept { return channel < kChannels ? pulse_ns_[channel] : 0; }

 private:
  std::uint32_t pulse_ns_[kChannels] = {};
  bool enabled_[kChannels] = {};
};

class FakeWatchdog final : public hal::Watchdog {
 public:
  explicit FakeWatchdog(bool caused_last_reset = false) noexcept : caused_last_reset_(caused_last_reset) {}
  void start(std::uint32_t timeout_ms) noexcept override {
    timeout_ms_ = timeout_ms;
    started_ = true;
  }
  void kick() noexcept override { ++kicks_; }
  bool caused_last_reset() const noexcept override { return caused_last_reset_; }

  bool started() const noexcept { return started_; }
  std::uint32_t timeout_ms() const noexcept { return timeout_ms_; }
  std::uint64_t kicks() const noexcept { return kicks_; }

 private:
  std::uint64_t kicks_ = 0;
  std::uint32_t timeout_ms_ = 0;
  bool started_ = false;
  bool caused_last_reset_ = false;
};

class FakeConfigStore final : public hal::ConfigStore {
 public:
  static constexpr std::size_t kCapacity = 256;

  std::size_t capacity() const noexcept override { return kCapacity; }
  hal::ConfigStoreStatus read(std::uint8_t* out, std::size_t size) const noexcept override;
  hal::ConfigStoreStatus write(const std::uint8_t* data, std::size_t size) noexcept override;

  // Test side: flip one stored byte (a corrupted flash page).
  void corrupt(std::size_t offset) noexcept;
  void erase() noexcept { size_ = 0; }

 private:
  std::uint8_t bytes_[kCapacity] = {};
  std::size_t size_ = 0;
};

}  // namespace coopnav::firmware::fake
