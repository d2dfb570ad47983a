// A translation unit of the generated codec built like firmware code
// (-fno-exceptions -fno-rtti, warnings as errors): proves the header is usable on
// the MCU side, and gives the unit test something from that build to run.
#pragma once

#include <cstdint>

namespace coopnav::proto::test {

// Encodes and decodes one frame of every message; returns how many round trips
// reproduced their input exactly (equal to kMessageCount when all is well).
std::uint32_t freestanding_round_trips() noexcept;

}  // namespace coopnav::proto::test
