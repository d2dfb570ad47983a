// Fuzz target: the IR client's reading of an IRTrans server's replies
// (host/ir: LineReader::read_line over a stream socket, then parse_reply), on
// arbitrary bytes from the "server". A local socketpair stands in for the TCP
// connection (recv() semantics are the same; no network).
//
// Invariants:
//  - LineReader hands out the input's lines in order, each ending in '\n',
//    each a slice of at most LineReader::kCapacity bytes; their concatenation
//    is a prefix of the input; a line longer than the buffer gives kTooLong,
//    and the end of the stream kClosed;
//  - parse_reply accepts a line only when its five-digit length field equals
//    the line's length; an accepted reply is "RESULT OK" or "RESULT ERROR: "
//    + text, and format_reply of what was parsed gives the line back (the
//    round trip), except for a '\r' before the newline, which parse_reply drops;
//  - parse_request / format_send_request (the client's own requests):
//    formatting then parsing gives back the same remote and command.
#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "coopnav/ir/irtrans_protocol.hpp"
#include "coopnav/ir/tcp.hpp"
#include "fuzz_support.hpp"

using namespace coopnav;
using namespace coopnav::ir;

namespace {

void check_reply(std::string_view line) {
  const ParsedReply r = parse_reply(line);
  if (r.kind == ReplyParse::kMalformed) return;
  FUZZ_CHECK(line.size() >= 9 && line.substr(0, 2) == "**" && line.back() == '\n', std::string(line));
  const std::size_t length = std::stoul(std::string(line.substr(2, 5)));
  FUZZ_CHECK(length == line.size(), "accepted a reply whose length field is wrong: " + std::string(line));
  char again[kMaxLineBytes * 4];
  const std::string_view error = r.kind == ReplyParse::kError ? r.error : std::string_view{};
  FUZZ_CHECK(r.kind == ReplyParse::kOk || !error.empty() || line.find("RESULT ERROR: ") != std::string_view::npos,
             std::string(line));
  const std::size_t n = format_reply(error, again, sizeof again);
  std::string want(line);
  if (want.size() >= 2 && want[want.size() - 2] == '\r') {
    want.erase(want.size() - 2, 1);  // parse_reply drops it; then the length field is one more than the line
    FUZZ_CHECK(n == want.size(), "round trip length with CR: " + std::string(line));
    FUZZ_CHECK(std::string_view(again, n).substr(7) == std::string_view(want).substr(7),
               "round trip with CR: " + std::string(line));
    return;
  }
  if (r.kind == ReplyParse::kError && error.empty()) {
    // "RESULT ERROR: " with no text formats as "RESULT OK" (an empty error means OK).
    return;
  }
  FUZZ_CHECK(std::string_view(again, n) == want, "format_reply(parse_reply(line)) != line: " + std::string(line));
}

void check_request_round_trip(std::string_view text) {
  // remote,command from the input split at its first comma (or its middle).
  const std::size_t comma = text.find(',');
  const std::string_view remote = text.substr(0, comma == std::string_view::npos ? text.size() / 2 : comma);
  const std::string_view command =
      comma == std::string_view::npos ? text.substr(text.size() / 2) : text.substr(comma + 1);
  char line[kMaxLineBytes];
  const std::size_t n = format_send_request(remote, command, line, sizeof line);
  if (n == 0) return;
  FUZZ_CHECK(line[n - 1] == '\n', "a request without its newline");
  const ParsedRequest p = parse_request(std::string_view(line, n - 1));
  FUZZ_CHECK(p.kind == RequestParse::kSend && p.remote == remote && p.command == command,
             "parse_request(format_send_request(r, c)) != (r, c): " + std::string(line, n));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  check_request_round_trip(input.substr(0, 300));
  int sv[2];
  FUZZ_CHECK(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) == 0, "socketpair");
  Fd reader_end(sv[0]), writer_end(sv[1]);
  ::fcntl(reader_end.get(), F_SETFL, O_NONBLOCK);
  // The whole input is in the socket before reading (a local socket's buffer holds far more than -max_len).
  FUZZ_CHECK(write_all(writer_end.get(), input, 1000) == IoStatus::kOk, "write to the socketpair");
  ::shutdown(writer_end.get(), SHUT_WR);

  LineReader reader;
  std::size_t consumed = 0;
  for (;;) {
    std::string_view line;
    const IoStatus s = reader.read_line(reader_end.get(), line, 0);
    if (s == IoStatus::kOk) {
      FUZZ_CHECK(!line.empty() && line.back() == '\n' && line.size() <= LineReader::kCapacity, "line shape");
      FUZZ_CHECK(line.find('\n') == line.size() - 1, "a line holds two newlines");
      FUZZ_CHECK(input.substr(consumed, line.size()) == line, "the line is not the next slice of the input");
      consumed += line.size();
      check_reply(line);
      continue;
    }
    if (s == IoStatus::kTooLong) {
      // The rest holds a line longer than the buffer: no newline in the next kCapacity bytes.
      const std::string_view rest = input.substr(consumed);
      FUZZ_CHECK(rest.size() >= LineReader::kCapacity &&
                     rest.substr(0, LineReader::kCapacity).find('\n') == std::string_view::npos,
                 "kTooLong for a line that fits");
      break;
    }
    FUZZ_CHECK(s == IoStatus::kClosed, "read_line status " + std::to_string(static_cast<int>(s)));
    FUZZ_CHECK(input.substr(consumed).find('\n') == std::string_view::npos, "kClosed with a complete line left");
    break;
  }
  return 0;
}
