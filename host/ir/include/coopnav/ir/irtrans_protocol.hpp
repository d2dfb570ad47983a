// coopnav/ir/irtrans_protocol.hpp — the IRTrans server's ASCII protocol, both
// directions, as used by the host's IR client (host/ir) and the simulator's
// IRTrans server (host/sim).
//
// On connect the client sends the 4 bytes "ASCI" to select ASCII mode; then
// each request is one line, e.g. "Asnd robosapien,walk_forward\n". Each reply
// is one line "**NNNNN RESULT OK\n" or "**NNNNN RESULT ERROR: <text>\n", where
// NNNNN is the reply's total length in bytes, newline included, as five
// decimal digits (the irserver's own format).
//
// All functions write into caller buffers: no allocation, O(line length),
// noexcept. They are not called from the real-time loop (the IR link runs on
// its own thread) but could be.
#pragma once

#include <cstddef>
#include <string_view>

namespace coopnav::ir {

inline constexpr std::string_view kAsciiModeHello = "ASCI";
inline constexpr std::size_t kMaxLineBytes = 256;  // longest request or reply either side accepts
inline constexpr unsigned short kIrTransDefaultPort = 21000;

// "Asnd <remote>,<command>\n" into out; returns the length, or 0 when it does not fit.
std::size_t format_send_request(std::string_view remote, std::string_view command, char* out,
                                std::size_t capacity) noexcept;

enum class RequestParse { kSend, kUnknownVerb, kMalformed };

struct ParsedRequest {
  RequestParse kind = RequestParse::kMalformed;
  std::string_view remote;  // views into the parsed line
  std::string_view command;
};

// Parses one request line (without its newline; a trailing '\r' is ignored).
ParsedRequest parse_request(std::string_view line) noexcept;

// "**NNNNN RESULT OK\n" or "**NNNNN RESULT ERROR: <error>\n" (error empty = OK).
// Returns the length, or 0 when it does not fit.
std::size_t format_reply(std::string_view error, char* out, std::size_t capacity) noexcept;

enum class ReplyParse { kOk, kError, kMalformed };

struct ParsedReply {
  ReplyParse kind = ReplyParse::kMalformed;
  std::string_view error;  // the text after "RESULT ERROR: "
};

// Parses one reply line including its newline, checking the length field.
ParsedReply parse_reply(std::string_view line_with_newline) noexcept;

}  // namespace coopnav::ir
