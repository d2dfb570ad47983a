// coopnav/ir/irtrans_server.hpp — the IRTrans server the simulator runs.
//
// Speaks the IRTrans ASCII protocol over TCP on loopback like the real
// irserver (see coopnav/ir/irtrans_protocol.hpp): a client sends "ASCI", then
// "Asnd <remote>,<command>" lines; each gets "**NNNNN RESULT OK" or
// "**NNNNN RESULT ERROR: <reason>". Known remote/command pairs come from the
// IR command table (protocols/robosapien_ir.tsv) and are handed to the
// simulated humanoid through a callback. The host's IR client is the real one.
//
// Single-threaded: the owner calls poll() (from the simulation thread, or a
// thread of its own). Not real-time code. Memory: fixed (kMaxClients slots).
#pragma once

#include <cstdint>
#include <functional>

#include "coopnav/ir/ir_codes.hpp"
#include "coopnav/ir/tcp.hpp"

namespace coopnav::ir {

class IrTransServer {
 public:
  static constexpr int kMaxClients = 4;

  using CommandHandler = std::function<void(HumanoidCommand)>;

  // Listens on 127.0.0.1:port (0 = a free port). Throws std::runtime_error on failure.
  explicit IrTransServer(std::uint16_t port = 0);

  std::uint16_t port() const noexcept { return port_; }

  // Accepts connections and answers requests for up to timeout_ms (returns
  // early once at least one request was answered). Calls `on_command` for
  // every accepted command, in arrival order. Returns the number of requests
  // answered (accepted or refused).
  int poll(int timeout_ms, const CommandHandler& on_command);

  // Closes every client connection (to test the client's reconnect).
  void drop_clients() noexcept;
  // Takes the server away (false: every connection closed, the port no longer
  // listens, so connecting is refused) or brings it back on the same port
  // (true). Returns false when listening again failed (the port was taken).
  bool set_available(bool available) noexcept;
  bool available() const noexcept { return listener_.valid(); }

  std::uint64_t commands_accepted() const noexcept { return accepted_; }
  std::uint64_t requests_refused() const noexcept { return refused_; }
  int clients() const noexcept;

 private:
  struct Client {
    Fd fd;
    bool ascii_mode = false;
    LineReader reader;
  };

  void accept_pending() noexcept;
  // Handles what client `c` has sent; false when it must be closed.
  bool serve(Client& c, const CommandHandler& on_command, int& answered);

  Fd listener_;
  std::uint16_t port_ = 0;
  Client clients_[kMaxClients];
  std::uint64_t accepted_ = 0;
  std::uint64_t refused_ = 0;
};

}  // namespace coopnav::ir
