// The IR client (IrLink) against the IRTrans server over real TCP on loopback.
#include <CppUTest/TestHarness.h>

#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "coopnav/ir/ir_link.hpp"
#include "coopnav/ir/irtrans_protocol.hpp"
#include "coopnav/ir/irtrans_server.hpp"
#include "coopnav/ir/tcp.hpp"

using namespace coopnav::ir;
using namespace std::chrono_literals;

namespace {

// Runs the server's poll loop on a thread and records what the humanoid got.
class ServedHumanoid {
 public:
  ServedHumanoid() : thread_([this] { run(); }) {}
  ~ServedHumanoid() {
    done_ = true;
    thread_.join();
  }
  std::uint16_t port() const { return server_.port(); }
  std::vector<HumanoidCommand> received() {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_;
  }
  // Returns once the server thread has closed every client connection.
  void drop_clients() {
    const int before = drops_done_.load();
    drop_ = true;
    while (drops_done_.load() == before) std::this_thread::sleep_for(1ms);
  }
  // Waits until `pred(received())` holds or 5 s pass.
  template <class Pred>
  bool wait_for(Pred pred) {
    for (int i = 0; i < 500; ++i) {
      if (pred(received())) return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }

 private:
  void run() {
    while (!done_) {
      if (drop_.exchange(false)) {
        server_.drop_clients();
        ++drops_done_;
      }
      server_.poll(10, [this](HumanoidCommand c) {
        std::lock_guard<std::mutex> lock(mutex_);
        received_.push_back(c);
      });
    }
  }
  IrTransServer server_{0};
  std::mutex mutex_;
  std::vector<HumanoidCommand> received_;
  std::atomic<bool> done_{false};
  std::atomic<bool> drop_{false};
  std::atomic<int> drops_done_{0};
  std::thread thread_;
};

IrLinkConfig fast_config(std::uint16_t port) {
  IrLinkConfig c;
  c.port = port;
  c.repeat_period_ns = 100'000'000;  // 100 ms
  c.backoff_initial_ns = 20'000'000;
  c.backoff_max_ns = 100'000'000;
  c.poll_period_ns = 2'000'000;
  return c;
}

std::size_t count(const std::vector<HumanoidCommand>& v, HumanoidCommand c) {
  std::size_t n = 0;
  for (HumanoidCommand x : v) n += x == c ? 1 : 0;
  return n;
}

}  // namespace

TEST_GROUP(IrLinkLoopback){};

TEST(IrLinkLoopback, StartSendsStopAndACommandReachesTheHumanoid) {
  ServedHumanoid humanoid;
  IrLink link(fast_config(humanoid.port()));
  link.start();
  CHECK_TRUE(link.request(HumanoidCommand::kWalkForward));
  CHECK_TRUE(humanoid.wait_for([](const auto& r) { return count(r, HumanoidCommand::kWalkForward) >= 1; }));
  const auto r = humanoid.received();
  CHECK(r.front() == HumanoidCommand::kStop);  // start() stops the humanoid first
  link.stop();
}

TEST(IrLinkLoopback, AnUnchangedCommandIsRepeatedAtTheRepeatRate) {
  ServedHumanoid humanoid;
  IrLink link(fast_config(humanoid.port()));
  link.start();
  link.request(HumanoidCommand::kTurnLeft);
  // 100 ms period: at least 4 sends within ~0.5 s (first one immediate).
  CHECK_TRUE(humanoid.wait_for([](const auto& r) { return count(r, HumanoidCommand::kTurnLeft) >= 4; }));
  link.stop();
}

TEST(IrLinkLoopback, StopSendsStopToTheHumanoidLast) {
  ServedHumanoid humanoid;
  IrLink link(fast_config(humanoid.port()));
  link.start();
  link.request(HumanoidCommand::kWalkForward);
  CHECK_TRUE(humanoid.wait_for([](const auto& r) { return count(r, HumanoidCommand::kWalkForward) >= 1; }));
  link.stop();
  CHECK_TRUE(humanoid.wait_for([](const auto& r) { return !r.empty() && r.back() == HumanoidCommand::kStop; }));
  CHECK(link.status().commands_sent >= 3);  // stop, walk_forward, stop
}

TEST(IrLinkLoopback, ReconnectsAfterTheServerDropsTheConnection) {
  ServedHumanoid humanoid;
  IrLink link(fast_config(humanoid.port()));
  link.start();
  link.request(HumanoidCommand::kWalkForward);
  CHECK_TRUE(humanoid.wait_for([](const auto& r) { return count(r, HumanoidCommand::kWalkForward) >= 1; }));
  humanoid.drop_clients();
  link.request(HumanoidCommand::kTurnRight);
  CHECK_TRUE(humanoid.wait_for([](const auto& r) { return count(r, HumanoidCommand::kTurnRight) >= 1; }));
  const IrLinkStatus s = link.status();
  CHECK(s.reconnects >= 1);
  CHECK(s.send_failures >= 1);
  link.stop();
}

TEST(IrLinkLoopback, UnreachableServerIsAClearErrorAtStart) {
  // A port nobody listens on: bind one, then close it.
  std::uint16_t port = 0;
  { TcpResult r = tcp_listen_loopback(0, port); }
  IrLink link(fast_config(port));
  try {
    link.start();
    FAIL("start() should have thrown");
  } catch (const std::runtime_error& e) {
    STRCMP_CONTAINS("cannot reach the IRTrans server at 127.0.0.1:", e.what());
    STRCMP_CONTAINS("Connection refused", e.what());
  }
}

TEST_GROUP(IrTransServerReplies) {
  ServedHumanoid* humanoid = nullptr;
  Fd fd;
  LineReader reader;
  void setup() override {
    humanoid = new ServedHumanoid();
    TcpResult r = tcp_connect("127.0.0.1", humanoid->port(), 1000);
    CHECK_TRUE(r.fd.valid());
    fd = std::move(r.fd);
    CHECK(write_all(fd.get(), "ASCI", 1000) == IoStatus::kOk);
  }
  void teardown() override {
    fd.reset();
    delete humanoid;
  }
  std::string exchange(std::string_view request) {
    CHECK(write_all(fd.get(), request, 1000) == IoStatus::kOk);
    std::string_view line;
    CHECK(reader.read_line(fd.get(), line, 2000) == IoStatus::kOk);
    return std::string(line);
  }
};

TEST(IrTransServerReplies, KnownCommandIsAcceptedAndObeyed) {
  STRCMP_EQUAL("**00018 RESULT OK\n", exchange("Asnd robosapien,walk_backward\n").c_str());
  CHECK_TRUE(humanoid->wait_for([](const auto& r) { return count(r, HumanoidCommand::kWalkBackward) == 1; }));
}

TEST(IrTransServerReplies, UnknownRemoteAndCommandAreRefusedByName) {
  STRCMP_EQUAL("**00042 RESULT ERROR: Remote tv not found\n", exchange("Asnd tv,power\n").c_str());
  STRCMP_EQUAL("**00046 RESULT ERROR: Command dance not found\n", exchange("Asnd robosapien,dance\n").c_str());
  CHECK_TRUE(humanoid->received().empty());
}

TEST(IrTransServerReplies, MalformedLinesGetAnErrorAndTheConnectionSurvives) {
  const ParsedReply bad = parse_reply(exchange("Asnd robosapien\n"));
  CHECK(bad.kind == ReplyParse::kError);
  const ParsedReply verb = parse_reply(exchange("Axyz\r\n"));
  CHECK(verb.kind == ReplyParse::kError);
  STRCMP_EQUAL("**00018 RESULT OK\n", exchange("Asnd robosapien,stop\r\n").c_str());
}

// Stepped (lock-step) mode: the link acts only at the loop times the driver
// gives, whatever wall time passes in between, so repeats and reconnects fall
// on the same loop times in any build on any machine.
namespace {

struct SteppedRig {
  ServedHumanoid humanoid;
  IrLink link;
  explicit SteppedRig(IrLinkConfig c) : link(with_stepped(c, humanoid.port())) { link.start(); }
  static IrLinkConfig with_stepped(IrLinkConfig c, std::uint16_t port) {
    c.port = port;
    c.stepped = true;
    return c;
  }
  // One service pass at loop time t_ms; waits (wall time) until it is done.
  void at(int t_ms) {
    link.service_at(static_cast<std::int64_t>(t_ms) * 1'000'000);
    for (int i = 0; i < 5000 && !link.service_done(); ++i) std::this_thread::sleep_for(1ms);
    CHECK_TRUE(link.service_done());
  }
};

}  // namespace

TEST(IrLinkLoopback, SteppedRepeatsFollowTheLoopClockNotTheWallClock) {
  SteppedRig rig(fast_config(0));                                                  // repeat period 100 ms of loop time
  CHECK_TRUE(rig.humanoid.wait_for([](const auto& r) { return r.size() == 1; }));  // start()'s stop
  rig.link.request(HumanoidCommand::kTurnLeft);
  rig.at(20);  // new command: sent at once
  CHECK_TRUE(rig.humanoid.wait_for([](const auto& r) { return count(r, HumanoidCommand::kTurnLeft) == 1; }));
  // 300 ms of wall time pass, but no loop time: no repeat.
  std::this_thread::sleep_for(300ms);
  rig.at(40);
  rig.at(119);
  LONGS_EQUAL(1, count(rig.humanoid.received(), HumanoidCommand::kTurnLeft));
  rig.at(120);  // 100 ms of loop time after the send: repeated
  CHECK_TRUE(rig.humanoid.wait_for([](const auto& r) { return count(r, HumanoidCommand::kTurnLeft) == 2; }));
  rig.at(200);
  rig.at(220);
  CHECK_TRUE(rig.humanoid.wait_for([](const auto& r) { return count(r, HumanoidCommand::kTurnLeft) == 3; }));
  LONGS_EQUAL(4, rig.link.status().commands_sent);  // stop + three turn_left
  rig.link.request(HumanoidCommand::kStop);
  rig.at(240);
  rig.link.stop();  // `stop` was the last acknowledged command: nothing more is sent
  LONGS_EQUAL(5, rig.link.status().commands_sent);
}

TEST(IrLinkLoopback, SteppedReconnectBackoffRunsOnLoopTime) {
  IrLinkConfig c = fast_config(0);
  c.backoff_initial_ns = 20'000'000;  // 20, 40, 80, 100 ms of loop time
  SteppedRig rig(c);
  rig.link.request(HumanoidCommand::kWalkForward);
  rig.at(0);
  CHECK_TRUE(rig.humanoid.wait_for([](const auto& r) { return count(r, HumanoidCommand::kWalkForward) == 1; }));
  rig.humanoid.drop_clients();
  rig.link.request(HumanoidCommand::kTurnRight);
  rig.at(10);  // the send fails: disconnected, next try at 10 + 20 ms
  CHECK_FALSE(rig.link.status().connected);
  std::this_thread::sleep_for(200ms);  // wall time alone reconnects nothing
  rig.at(29);
  CHECK_FALSE(rig.link.status().connected);
  LONGS_EQUAL(0, rig.link.status().reconnects);
  rig.at(30);  // the backoff ran out in loop time: reconnect and send the wanted command
  CHECK_TRUE(rig.link.status().connected);
  LONGS_EQUAL(1, rig.link.status().reconnects);
  CHECK_TRUE(rig.humanoid.wait_for([](const auto& r) { return count(r, HumanoidCommand::kTurnRight) == 1; }));
  rig.link.stop();  // the last acknowledged command was turn_right: stop is sent
  CHECK_TRUE(rig.humanoid.wait_for([](const auto& r) { return !r.empty() && r.back() == HumanoidCommand::kStop; }));
}
