// coopnav/ir/repeat_scheduler.hpp — when the IR thread sends what.
//
// Pure logic, separated from the socket so it can be tested exactly: a new
// command is due at once; an unchanged one again every repeat period; after a
// failed send the same command is due again as soon as the link is back.
// Header-only, O(1), no allocation, real-time safe.
#pragma once

#include <cstdint>
#include <optional>

#include "coopnav/ir/ir_codes.hpp"

namespace coopnav::ir {

class RepeatScheduler {
 public:
  explicit constexpr RepeatScheduler(std::int64_t repeat_period_ns) noexcept : period_ns_(repeat_period_ns) {}

  // The loop asked for `command` (it may be the same as before).
  constexpr void request(HumanoidCommand command) noexcept {
    if (!wanted_ || *wanted_ != command) {
      wanted_ = command;
      due_now_ = true;
    }
  }

  // The command to send now, if any.
  constexpr std::optional<HumanoidCommand> due(std::int64_t now_ns) const noexcept {
    if (!wanted_) return std::nullopt;
    if (due_now_ || now_ns >= last_sent_ns_ + period_ns_) return wanted_;
    return std::nullopt;
  }

  // The command returned by due() was delivered (acked or refused) at now_ns.
  constexpr void sent(std::int64_t now_ns) noexcept {
    due_now_ = false;
    last_sent_ns_ = now_ns;
  }
  // It could not be delivered: due again at the next chance.
  constexpr void failed() noexcept { due_now_ = true; }

  constexpr std::optional<HumanoidCommand> wanted() const noexcept { return wanted_; }

 private:
  std::int64_t period_ns_;
  std::optional<HumanoidCommand> wanted_;
  bool due_now_ = false;
  std::int64_t last_sent_ns_ = 0;
};

}  // namespace coopnav::ir
