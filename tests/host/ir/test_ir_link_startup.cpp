// IrLink::start() against servers that are not IRTrans, or are slow: only a
// well-formed acknowledgement of the first `stop` passes, and every wait is a
// deadline that a server trickling bytes cannot stretch.
#include <CppUTest/TestHarness.h>

#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "coopnav/ir/ir_link.hpp"
#include "coopnav/ir/tcp.hpp"

using namespace coopnav::ir;
using namespace std::chrono_literals;

namespace {

// Accepts one client, reads what it sends until its first newline, then
// writes `reply`, `byte_gap` apart per byte (zero: all at once).
class ScriptedServer {
 public:
  ScriptedServer(std::string reply, std::chrono::milliseconds byte_gap) : reply_(std::move(reply)), gap_(byte_gap) {
    TcpResult l = tcp_listen_loopback(0, port_);
    CHECK_TRUE(l.fd.valid());
    listener_ = std::move(l.fd);
    thread_ = std::thread([this] { run(); });
  }
  ~ScriptedServer() {
    done_ = true;
    thread_.join();
  }
  std::uint16_t port() const { return port_; }

 private:
  void run() {
    Fd client;
    while (!done_ && !client.valid()) {
      client = Fd(::accept4(listener_.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC));
      if (!client.valid()) std::this_thread::sleep_for(2ms);
    }
    LineReader reader;
    std::string_view line;
    while (!done_ && reader.read_line(client.get(), line, 50) != IoStatus::kOk) {
    }
    for (std::size_t i = 0; i < reply_.size() && !done_; ++i) {
      const std::size_t n = gap_.count() == 0 ? reply_.size() : 1;
      (void)write_all(client.get(), std::string_view(reply_).substr(i, n), 1000);
      i += n - 1;
      if (gap_.count() != 0) std::this_thread::sleep_for(gap_);
    }
    while (!done_) std::this_thread::sleep_for(5ms);  // keep the connection open
  }
  std::string reply_;
  std::chrono::milliseconds gap_;
  std::uint16_t port_ = 0;
  Fd listener_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

IrLinkConfig config_for(std::uint16_t port) {
  IrLinkConfig c;
  c.port = port;
  c.connect_timeout_ms = 1000;
  c.reply_timeout_ms = 1000;
  return c;
}

// start() against `reply`: the exception's text ("" when it passed).
std::string start_against(const std::string& reply) {
  ScriptedServer server(reply, 0ms);
  IrLink link(config_for(server.port()));
  try {
    link.start();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  link.stop();
  return "";
}

}  // namespace

TEST_GROUP(IrLinkStartup){};

TEST(IrLinkStartup, AWellFormedAcknowledgementPasses) {
  STRCMP_EQUAL("", start_against("**00018 RESULT OK\n").c_str());
}

TEST(IrLinkStartup, AnHttpServerIsRefusedWithWhatItSaid) {
  const std::string m = start_against("HTTP/1.1 400 Bad Request\r\n");
  STRCMP_CONTAINS("did not acknowledge `stop`", m.c_str());
  STRCMP_CONTAINS("HTTP/1.1 400 Bad Request\\r\\n", m.c_str());
  STRCMP_CONTAINS("127.0.0.1:", m.c_str());
}

TEST(IrLinkStartup, AnIrTransErrorIsRefused) {
  const std::string m = start_against("**00037 RESULT ERROR: unknown remote\n");
  STRCMP_CONTAINS("did not acknowledge `stop`", m.c_str());
  STRCMP_CONTAINS("RESULT ERROR: unknown remote", m.c_str());
}

TEST(IrLinkStartup, AWrongLengthFieldIsRefused) {
  STRCMP_CONTAINS("did not acknowledge `stop`", start_against("**00099 RESULT OK\n").c_str());
}

TEST(IrLinkStartup, ATricklingServerCannotHoldStartUpPastTheReplyDeadline) {
  // One byte every 0.3 s: each byte comes well inside a 1 s timeout, the whole
  // reply (18 bytes) would take 5.4 s. The reply's deadline ends it after ~1 s.
  ScriptedServer server("**00018 RESULT OK\n", 300ms);
  IrLink link(config_for(server.port()));
  const auto t0 = std::chrono::steady_clock::now();
  std::string m;
  try {
    link.start();
  } catch (const std::runtime_error& e) {
    m = e.what();
  }
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  STRCMP_CONTAINS("did not answer an IRTrans ASCII request within 1000 ms", m.c_str());
  CHECK_TEXT(took_s < 2.5, std::to_string(took_s).c_str());
  CHECK(took_s >= 0.9);
}

// The operator's Ctrl-C (here an eventfd standing for coopnav run's signalfd)
// ends a start-up that waits on a silent server at once, not at the deadline.
TEST(IrLinkStartup, AnInterruptEndsTheWaitAtOnce) {
  ScriptedServer server("", 0ms);  // accepts, reads, never answers
  IrLinkConfig c = config_for(server.port());
  c.reply_timeout_ms = 5000;
  IrLink link(c);
  Fd interrupt(::eventfd(0, EFD_CLOEXEC));
  CHECK_TRUE(interrupt.valid());
  std::thread operator_thread([&] {
    std::this_thread::sleep_for(200ms);
    const std::uint64_t one = 1;
    CHECK_EQUAL(8, ::write(interrupt.get(), &one, sizeof one));
  });
  const auto t0 = std::chrono::steady_clock::now();
  std::string m;
  try {
    link.start(interrupt.get());
  } catch (const std::runtime_error& e) {
    m = e.what();
  }
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  operator_thread.join();
  STRCMP_CONTAINS("to acknowledge `stop`: interrupted", m.c_str());
  CHECK_TEXT(took_s < 2.0, std::to_string(took_s).c_str());  // the deadline was 5 s
}

// stop() cancels an exchange in flight with a server that went silent: it
// then costs one final exchange (its deadline), not the one in flight too.
TEST(IrLinkStartup, StopCancelsTheExchangeInFlight) {
  ScriptedServer server("**00018 RESULT OK\n", 0ms);  // acknowledges the first stop, then silent
  IrLinkConfig c = config_for(server.port());
  c.reply_timeout_ms = 3000;
  c.repeat_period_ns = 50'000'000;
  IrLink link(c);
  link.start();
  CHECK_TRUE(link.request(HumanoidCommand::kWalkForward));
  std::this_thread::sleep_for(300ms);  // the walk request is sent and its reply awaited
  const auto t0 = std::chrono::steady_clock::now();
  link.stop();
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Without cancelling: ~2.7 s of the walk's wait + 3 s of the final stop's.
  CHECK_TEXT(took_s < 4.5, std::to_string(took_s).c_str());
}
