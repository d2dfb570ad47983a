// Fuzz target: the simulator's IRTrans server (host/ir irtrans_server, run by
// host/sim's world) on arbitrary bytes from one client, over TCP on loopback
// (127.0.0.1 only: the server listens nowhere else).
//
// Invariants:
//  - a client whose first 4 bytes are not "ASCI" is closed without a reply;
//  - otherwise every complete request line gets exactly one reply, in order,
//    and each reply is a valid IRTrans reply (parse_reply: the length field
//    matches) that says OK exactly when parse_request (host/ir
//    irtrans_protocol) finds a send of a remote,command pair of the IR table
//    (protocols/robosapien_ir.tsv), whose command reaches the handler;
//  - the server's counters (commands_accepted, requests_refused) match the replies;
//  - a line longer than the server's buffer closes the connection, with the
//    lines before it answered.
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "coopnav/ir/ir_codes.hpp"
#include "coopnav/ir/irtrans_protocol.hpp"
#include "coopnav/ir/irtrans_server.hpp"
#include "coopnav/ir/tcp.hpp"
#include "fuzz_support.hpp"

using namespace coopnav;
using namespace coopnav::ir;

namespace {

IrTransServer& server() {
  static IrTransServer s(0);
  return s;
}

struct Expected {
  std::size_t replies = 0;
  std::vector<bool> ok;  // per reply
  std::vector<HumanoidCommand> commands;
  bool closes_early = false;  // a line longer than the buffer
};

Expected model(std::string_view input) {
  Expected e;
  if (input.size() < kAsciiModeHello.size() || input.substr(0, 4) != kAsciiModeHello) return e;
  std::string_view rest = input.substr(4);
  for (;;) {
    const std::size_t nl = rest.find('\n');
    // LineReader (host/ir tcp.hpp) holds kCapacity bytes: a longer line ends the connection.
    if (nl == std::string_view::npos) {
      e.closes_early = rest.size() >= LineReader::kCapacity;
      return e;
    }
    if (nl + 1 > LineReader::kCapacity) {
      e.closes_early = true;
      return e;
    }
    const ParsedRequest r = parse_request(rest.substr(0, nl));
    const IrCommandInfo* info = r.kind == RequestParse::kSend ? find_irtrans(r.remote, r.command) : nullptr;
    ++e.replies;
    e.ok.push_back(info != nullptr);
    if (info != nullptr) e.commands.push_back(info->command);
    rest.remove_prefix(nl + 1);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  IrTransServer& s = server();
  const std::uint64_t accepted_before = s.commands_accepted(), refused_before = s.requests_refused();

  TcpResult c = tcp_connect("127.0.0.1", s.port(), 1000);
  FUZZ_CHECK(c.fd.valid(), "connect to the server on loopback: errno " + std::to_string(c.error));
  FUZZ_CHECK(write_all(c.fd.get(), input, 1000) == IoStatus::kOk, "write the request bytes");
  ::shutdown(c.fd.get(), SHUT_WR);

  std::vector<HumanoidCommand> handled;
  const auto on_command = [&](HumanoidCommand command) { handled.push_back(command); };
  std::string replies;
  bool closed = false;
  for (int round = 0; round < 20000 && !closed; ++round) {
    s.poll(0, on_command);
    char buf[4096];
    for (;;) {
      const ssize_t n = ::recv(c.fd.get(), buf, sizeof buf, MSG_DONTWAIT);
      if (n > 0) {
        replies.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) closed = true;
      break;
    }
    if (!closed) {
      pollfd p{c.fd.get(), POLLIN, 0};
      ::poll(&p, 1, 1);
    }
  }
  FUZZ_CHECK(closed, "the server kept a client open after its stream ended");
  // Reset, not FIN, from this side: no TIME_WAIT piles up over millions of runs.
  const linger reset{1, 0};
  ::setsockopt(c.fd.get(), SOL_SOCKET, SO_LINGER, &reset, sizeof reset);
  c.fd.reset();
  FUZZ_CHECK(s.clients() == 0, "the server still holds the closed client");

  const Expected e = model(input);
  std::size_t count = 0, ok = 0;
  std::string_view rest = replies;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    FUZZ_CHECK(nl != std::string_view::npos, "a reply without its newline: " + std::string(rest));
    const ParsedReply r = parse_reply(rest.substr(0, nl + 1));
    FUZZ_CHECK(r.kind != ReplyParse::kMalformed,
               "the server sent a malformed reply: " + std::string(rest.substr(0, nl)));
    FUZZ_CHECK(count < e.ok.size(), "more replies than requests");
    FUZZ_CHECK((r.kind == ReplyParse::kOk) == e.ok[count],
               "reply " + std::to_string(count) + " is " + std::string(rest.substr(0, nl)));
    ok += r.kind == ReplyParse::kOk ? 1 : 0;
    ++count;
    rest.remove_prefix(nl + 1);
  }
  FUZZ_CHECK(count == e.replies, "replies " + std::to_string(count) + ", requests " + std::to_string(e.replies));
  FUZZ_CHECK(handled == e.commands, "the handler got other commands than the requests named");
  FUZZ_CHECK(s.commands_accepted() - accepted_before == ok, "commands_accepted");
  FUZZ_CHECK(s.requests_refused() - refused_before == count - ok, "requests_refused");
  return 0;
}
