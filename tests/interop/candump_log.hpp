// can-utils log formats for the interop tests: write `candump -L` lines, read
// `log2long` lines. Test code only.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "coopnav/shared/can_frame.hpp"

namespace coopnav::interop {

// "(1700000000.000100) vcan0 101#30750A": candump -L, standard ids as 3 hex digits,
// extended as 8, data in upper-case hex, no separators.
std::string candump_line(const CanFrame& frame, std::uint64_t timestamp_us, const std::string& interface);

// One line of `log2long` output ("(t)  vcan0  101   [3]  30 75 0A   '0u.'").
// Returns the frame, or nothing if the line is not a data frame line.
std::optional<CanFrame> parse_log2long_line(const std::string& line);

}  // namespace coopnav::interop
