// tests/firmware/boot_test_support.hpp — what the bootloader tests share: a
// RAM flash with the NOR rules, a flash that loses power after a byte budget
// (the never-bricks cut), a direct host-to-bootloader link (every frame the
// host sends is handled at once, answers are queued), and synthetic
// application images with a vector table and an identity record.
// Test code only (allocates).
#pragma once

#include <chrono>
#include <cstdint>
#include <cstring>
#include <deque>
#include <functional>
#include <random>
#include <vector>

#include "coopnav/bootloader/bootloader.hpp"
#include "coopnav/bootloader/flash.hpp"
#include "coopnav/shared/boot_image.hpp"

namespace coopnav::test {

class RamFlash final : public bootloader::Flash {
 public:
  RamFlash() : bytes(boot::kRegionSize, 0xFF) {}
  std::uint32_t size() const noexcept override { return boot::kRegionSize; }
  std::uint32_t page_size() const noexcept override { return boot::kFlashPageSize; }
  bootloader::FlashStatus read(std::uint32_t offset, std::uint8_t* out, std::uint32_t n) const noexcept override {
    if (offset > bytes.size() || n > bytes.size() - offset) return bootloader::FlashStatus::kOutOfRange;
    std::memcpy(out, bytes.data() + offset, n);
    return bootloader::FlashStatus::kOk;
  }
  bootloader::FlashStatus erase_page(std::uint32_t page) noexcept override {
    if (page >= boot::kRegionSize / boot::kFlashPageSize) return bootloader::FlashStatus::kOutOfRange;
    std::memset(bytes.data() + page * boot::kFlashPageSize, 0xFF, boot::kFlashPageSize);
    ++erases;
    return bootloader::FlashStatus::kOk;
  }
  bootloader::FlashStatus program(std::uint32_t offset, const std::uint8_t* data, std::uint32_t n) noexcept override {
    if (offset > bytes.size() || n > bytes.size() - offset || (offset & 1u) || (n & 1u)) {
      return bootloader::FlashStatus::kOutOfRange;
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      if (bytes[offset + i] != 0xFF) return bootloader::FlashStatus::kNotErased;
    }
    std::memcpy(bytes.data() + offset, data, n);
    return bootloader::FlashStatus::kOk;
  }
  std::vector<std::uint8_t> bytes;
  int erases = 0;
};

// Passes erase/program bytes through to `target` until `budget` bytes were
// touched, then stops in the middle of the operation (a power cut: a page
// half erased, a block half programmed) and fails everything after.
class CutFlash final : public bootloader::Flash {
 public:
  CutFlash(RamFlash& target, std::uint64_t budget) : target_(target), budget_(budget) {}
  std::uint32_t size() const noexcept override { return target_.size(); }
  std::uint32_t page_size() const noexcept override { return target_.page_size(); }
  bootloader::FlashStatus read(std::uint32_t offset, std::uint8_t* out, std::uint32_t n) const noexcept override {
    return cut_ ? bootloader::FlashStatus::kIoError : target_.read(offset, out, n);
  }
  bootloader::FlashStatus erase_page(std::uint32_t page) noexcept override {
    if (cut_) return bootloader::FlashStatus::kIoError;
    if (budget_ < boot::kFlashPageSize) {
      std::memset(target_.bytes.data() + page * boot::kFlashPageSize, 0xFF, static_cast<std::size_t>(budget_));
      cut_ = true;
      return bootloader::FlashStatus::kIoError;
    }
    budget_ -= boot::kFlashPageSize;
    return target_.erase_page(page);
  }
  bootloader::FlashStatus program(std::uint32_t offset, const std::uint8_t* data, std::uint32_t n) noexcept override {
    if (cut_) return bootloader::FlashStatus::kIoError;
    if (budget_ < n) {
      target_.program(offset, data, static_cast<std::uint32_t>(budget_ & ~std::uint64_t{1}));
      cut_ = true;
      return bootloader::FlashStatus::kIoError;
    }
    budget_ -= n;
    return target_.program(offset, data, n);
  }
  bool cut() const noexcept { return cut_; }

 private:
  RamFlash& target_;
  std::uint64_t budget_;
  bool cut_ = false;
};

inline std::uint32_t now_ms() {
  return static_cast<std::uint32_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
          .count());
}

// The board's side of a direct link: its answers go into a queue.
class BoardSide final : public CanPort {
 public:
  CanStatus send(const CanFrame& frame, std::uint64_t) noexcept override {
    if (drop_answer && drop_answer(frame)) return CanStatus::kOk;
    queue.push_back(frame);
    return CanStatus::kOk;
  }
  CanStatus receive(CanFrame&, std::uint64_t) noexcept override { return CanStatus::kTimeout; }
  CanStatus set_filters(const CanFilter*, std::size_t) noexcept override { return CanStatus::kOk; }
  CanBusState bus_state() const noexcept override { return CanBusState::kErrorActive; }
  CanCounters counters() const noexcept override { return {}; }
  std::deque<CanFrame> queue;
  std::function<bool(const CanFrame&)> drop_answer;
};

// The host's side: send() hands the frame to the bootloader at once.
class HostSide final : public CanPort {
 public:
  HostSide(BoardSide& board_side, bootloader::Bootloader*& board) : board_side_(board_side), board_(board) {}
  CanStatus send(const CanFrame& frame, std::uint64_t) noexcept override {
    ++sent;
    if (board_ != nullptr) board_->handle(frame, now_ms());
    return CanStatus::kOk;
  }
  CanStatus receive(CanFrame& out, std::uint64_t) noexcept override {
    if (board_side_.queue.empty()) return CanStatus::kTimeout;
    out = board_side_.queue.front();
    board_side_.queue.pop_front();
    return CanStatus::kOk;
  }
  CanStatus set_filters(const CanFilter*, std::size_t) noexcept override { return CanStatus::kOk; }
  CanBusState bus_state() const noexcept override { return CanBusState::kErrorActive; }
  CanCounters counters() const noexcept override { return {}; }
  std::uint64_t sent = 0;

 private:
  BoardSide& board_side_;
  bootloader::Bootloader*& board_;
};

// A plausible application image of `size` bytes: vector table (stack at the
// top of RAM, reset handler inside), identity record after it, then
// pseudo-random bytes from `seed`.
inline std::vector<std::uint8_t> make_test_image(std::uint8_t board_type, std::uint8_t major, std::uint8_t minor,
                                                 std::size_t size, std::uint32_t seed = 1) {
  std::vector<std::uint8_t> image(size);
  std::mt19937 rng(seed);
  for (auto& b : image) b = static_cast<std::uint8_t>(rng());
  const std::uint32_t sp = boot::kRamBaseAddress + boot::kRamSize;
  const std::uint32_t reset = boot::kAppBaseAddress + 0x201u;
  std::memcpy(image.data(), &sp, 4);
  std::memcpy(image.data() + 4, &reset, 4);
  boot::AppIdentity identity;
  identity.board_type = board_type;
  identity.firmware_major = major;
  identity.firmware_minor = minor;
  identity.git_hash = 0x1234'5678u + seed;
  std::memcpy(image.data() + 0x130, &identity, sizeof(identity));
  return image;
}

}  // namespace coopnav::test
