#include "coopnav/ir/irtrans_server.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "coopnav/ir/irtrans_protocol.hpp"

namespace coopnav::ir {

IrTransServer::IrTransServer(std::uint16_t port) {
  TcpResult r = tcp_listen_loopback(port, port_);
  if (!r.fd.valid()) {
    throw std::runtime_error("IRTrans simulator: cannot listen on 127.0.0.1:" + std::to_string(port) + ": " +
                             std::strerror(r.error));
  }
  listener_ = std::move(r.fd);
}

int IrTransServer::clients() const noexcept {
  int n = 0;
  for (const Client& c : clients_) n += c.fd.valid() ? 1 : 0;
  return n;
}

void IrTransServer::drop_clients() noexcept {
  for (Client& c : clients_) {
    c.fd.reset();
    c.ascii_mode = false;
    c.reader.clear();
  }
}

bool IrTransServer::set_available(bool available) noexcept {
  if (!available) {
    drop_clients();
    listener_.reset();
    return true;
  }
  if (listener_.valid()) return true;
  std::uint16_t port = 0;
  TcpResult r = tcp_listen_loopback(port_, port);
  if (!r.fd.valid()) return false;
  listener_ = std::move(r.fd);
  return true;
}

void IrTransServer::accept_pending() noexcept {
  for (;;) {
    const int fd = ::accept4(listener_.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;
    Client* slot = nullptr;
    for (Client& c : clients_) {
      if (!c.fd.valid()) {
        slot = &c;
        break;
      }
    }
    if (slot == nullptr) {  // full: refuse like irserver ("No more socket client")
      Fd refused(fd);
      continue;
    }
    slot->fd = Fd(fd);
    slot->ascii_mode = false;
    slot->reader.clear();
  }
}

bool IrTransServer::serve(Client& c, const CommandHandler& on_command, int& answered) {
  if (!c.ascii_mode) {
    std::string_view hello;
    const IoStatus s = c.reader.read_exact(c.fd.get(), kAsciiModeHello.size(), hello, 0);
    if (s == IoStatus::kTimeout) return true;                          // not all 4 bytes yet
    if (s != IoStatus::kOk || hello != kAsciiModeHello) return false;  // binary clients are not served
    c.ascii_mode = true;
  }
  for (;;) {
    std::string_view line;
    const IoStatus s = c.reader.read_line(c.fd.get(), line, 0);
    if (s == IoStatus::kTimeout) return true;
    if (s != IoStatus::kOk) return false;
    line.remove_suffix(1);  // '\n'

    char error[kMaxLineBytes] = {};
    const ParsedRequest req = parse_request(line);
    if (req.kind == RequestParse::kSend) {
      const IrCommandInfo* info = find_irtrans(req.remote, req.command);
      if (info != nullptr) {
        ++accepted_;
        on_command(info->command);
      } else if (!knows_remote(req.remote)) {
        std::snprintf(error, sizeof error, "Remote %.*s not found", static_cast<int>(req.remote.size()),
                      req.remote.data());
      } else {
        std::snprintf(error, sizeof error, "Command %.*s not found", static_cast<int>(req.command.size()),
                      req.command.data());
      }
    } else if (req.kind == RequestParse::kUnknownVerb) {
      std::snprintf(error, sizeof error, "Unknown command");
    } else {
      std::snprintf(error, sizeof error, "Illegal command format");
    }
    if (error[0] != '\0') ++refused_;
    char reply[kMaxLineBytes];
    const std::size_t n = format_reply(error, reply, sizeof reply);
    if (write_all(c.fd.get(), std::string_view(reply, n), 1000) != IoStatus::kOk) return false;
    ++answered;
  }
}

namespace {
std::int64_t now_ms() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000 + ts.tv_nsec / 1'000'000;
}
}  // namespace

int IrTransServer::poll(int timeout_ms, const CommandHandler& on_command) {
  pollfd fds[kMaxClients + 1];
  int answered = 0;
  const std::int64_t deadline_ms = now_ms() + timeout_ms;
  for (;;) {
    const int wait_ms = static_cast<int>(std::max<std::int64_t>(0, deadline_ms - now_ms()));
    int n = 0;
    fds[n++] = {listener_.valid() ? listener_.get() : -1, POLLIN, 0};
    for (Client& c : clients_) fds[n++] = {c.fd.valid() ? c.fd.get() : -1, POLLIN, 0};
    const int rc = ::poll(fds, static_cast<nfds_t>(n), wait_ms);
    if (rc < 0 && errno == EINTR) continue;
    if (rc <= 0) return answered;
    if (fds[0].revents & POLLIN) accept_pending();
    for (int i = 0; i < kMaxClients; ++i) {
      Client& c = clients_[i];
      if (!c.fd.valid() || fds[i + 1].revents == 0) continue;
      if (!serve(c, on_command, answered)) {
        c.fd.reset();
        c.ascii_mode = false;
        c.reader.clear();
      }
    }
    if (answered > 0 || now_ms() >= deadline_ms) return answered;
  }
}

}  // namespace coopnav::ir
