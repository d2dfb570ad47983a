#include "coopnav/ir/irtrans_protocol.hpp"

#include <cstring>

namespace coopnav::ir {
namespace {

constexpr std::string_view kResultOk = "RESULT OK";
constexpr std::string_view kResultError = "RESULT ERROR: ";
constexpr std::size_t kHeaderBytes = 8;  // "**NNNNN "

bool append(char* out, std::size_t capacity, std::size_t& at, std::string_view s) noexcept {
  if (at + s.size() > capacity) return false;
  std::memcpy(out + at, s.data(), s.size());
  at += s.size();
  return true;
}

bool valid_name(std::string_view s) noexcept {
  if (s.empty()) return false;
  for (char c : s) {
    if (c == ',' || c == ' ' || c == '\n' || c == '\r' || c == '\t') return false;
  }
  return true;
}

}  // namespace

std::size_t format_send_request(std::string_view remote, std::string_view command, char* out,
                                std::size_t capacity) noexcept {
  if (!valid_name(remote) || !valid_name(command)) return 0;
  std::size_t at = 0;
  const bool ok = append(out, capacity, at, "Asnd ") && append(out, capacity, at, remote) &&
                  append(out, capacity, at, ",") && append(out, capacity, at, command) &&
                  append(out, capacity, at, "\n");
  return ok ? at : 0;
}

ParsedRequest parse_request(std::string_view line) noexcept {
  ParsedRequest r;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  // 'A' selects an ASCII command; the verb follows.
  if (line.size() < 2 || line[0] != 'A') return r;
  line.remove_prefix(1);
  const std::size_t space = line.find(' ');
  const std::string_view verb = line.substr(0, space);
  if (verb != "snd") {
    r.kind = RequestParse::kUnknownVerb;
    return r;
  }
  if (space == std::string_view::npos) return r;
  const std::string_view args = line.substr(space + 1);
  const std::size_t comma = args.find(',');
  if (comma == std::string_view::npos) return r;
  const std::string_view remote = args.substr(0, comma);
  const std::string_view command = args.substr(comma + 1);
  if (!valid_name(remote) || !valid_name(command)) return r;
  r.kind = RequestParse::kSend;
  r.remote = remote;
  r.command = command;
  return r;
}

std::size_t format_reply(std::string_view error, char* out, std::size_t capacity) noexcept {
  const std::size_t body = error.empty() ? kResultOk.size() : kResultError.size() + error.size();
  const std::size_t total = kHeaderBytes + body + 1;
  if (total > capacity || total > 99999) return 0;
  std::size_t at = 0;
  out[at++] = '*';
  out[at++] = '*';
  std::size_t n = total;
  for (int d = 4; d >= 0; --d) {
    out[at + static_cast<std::size_t>(d)] = static_cast<char>('0' + n % 10);
    n /= 10;
  }
  at += 5;
  out[at++] = ' ';
  if (error.empty()) {
    append(out, capacity, at, kResultOk);
  } else {
    append(out, capacity, at, kResultError);
    append(out, capacity, at, error);
  }
  out[at++] = '\n';
  return at;
}

ParsedReply parse_reply(std::string_view line) noexcept {
  ParsedReply r;
  if (line.size() < kHeaderBytes + 1 || line[0] != '*' || line[1] != '*' || line[7] != ' ' || line.back() != '\n') {
    return r;
  }
  std::size_t length = 0;
  for (std::size_t i = 2; i < 7; ++i) {
    if (line[i] < '0' || line[i] > '9') return r;
    length = length * 10 + static_cast<std::size_t>(line[i] - '0');
  }
  if (length != line.size()) return r;
  std::string_view body = line.substr(kHeaderBytes, line.size() - kHeaderBytes - 1);
  if (!body.empty() && body.back() == '\r') body.remove_suffix(1);
  if (body == kResultOk) {
    r.kind = ReplyParse::kOk;
  } else if (body.substr(0, kResultError.size()) == kResultError) {
    r.kind = ReplyParse::kError;
    r.error = body.substr(kResultError.size());
  }
  return r;
}

}  // namespace coopnav::ir
