// A CanPort that hands out frames read from the fuzzer's input, then
// kTimeout (or, when the input says so, kInterfaceDown / kIoError once), and
// keeps what is sent. Harness code (tests/fuzz): not real-time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "coopnav/shared/can_port.hpp"
#include "fuzz_support.hpp"

namespace coopnav::fuzz {

class ScriptedCanPort final : public CanPort {
 public:
  // Frames still to deliver (front first).
  std::vector<CanFrame> incoming;
  std::size_t next = 0;
  std::vector<CanFrame> sent;
  CanStatus end_status = CanStatus::kTimeout;
  std::uint64_t delivered = 0;

  CanStatus send(const CanFrame& frame, std::uint64_t) noexcept override {
    sent.push_back(frame);
    return CanStatus::kOk;
  }
  CanStatus receive(CanFrame& out, std::uint64_t) noexcept override {
    if (next >= incoming.size()) return end_status;
    out = incoming[next++];
    ++delivered;
    return CanStatus::kOk;
  }
  CanStatus set_filters(const CanFilter*, std::size_t count) noexcept override {
    return count <= kMaxFilters ? CanStatus::kOk : CanStatus::kInvalidArgument;
  }
  CanBusState bus_state() const noexcept override { return CanBusState::kErrorActive; }
  CanCounters counters() const noexcept override { return {}; }
};

}  // namespace coopnav::fuzz
