// 8,000 frames/s (a saturated 1 Mbit/s bus) for 10 s from another process,
// with zero loss and no reordering, checked by sequence numbers.
#include <CppUTest/TestHarness.h>

#include <time.h>

#include <cstdio>
#include <string>

#include "child_process.hpp"
#include "coopnav/can/socketcan_port.hpp"
#include "vcan_interface.hpp"

using coopnav::CanFrame;
using coopnav::CanStatus;
using coopnav::can::SocketCanConfig;
using coopnav::can::SocketCanPort;
using coopnav::hil::ChildProcess;
using coopnav::hil::VcanInterface;

namespace {

constexpr int kFramesPerSecond = 8000;
constexpr int kSeconds = 10;
constexpr std::uint32_t kFrameCount = kFramesPerSecond * kSeconds;
constexpr std::uint32_t kId = 0x181;

double monotonic_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

std::uint32_t le32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

}  // namespace

TEST_GROUP(ThroughputHil){};

TEST(ThroughputHil, EightThousandFramesPerSecondForTenSecondsWithoutLoss) {
  VcanInterface vcan;
  SocketCanPort port;
  SocketCanConfig config;
  config.receive_buffer_bytes = 1 << 20;  // 1 MiB: ~100 ms of slack at 8 kframes/s
  CHECK(port.open(vcan.c_name(), config) == CanStatus::kOk);

  ChildProcess peer(
      {HIL_CAN_PEER_EXE, "send", vcan.name(), std::to_string(kFramesPerSecond), std::to_string(kFrameCount), "181"});
  std::uint32_t expected = 0;
  std::uint32_t out_of_order = 0;
  std::uint32_t corrupt = 0;
  double first_s = 0.0;
  double last_s = 0.0;
  CanFrame f;
  while (expected < kFrameCount && port.receive(f, 3'000'000'000ULL) == CanStatus::kOk) {
    if (f.id != kId || f.dlc != 8) continue;
    const std::uint32_t seq = le32(f.data);
    if (le32(f.data + 4) != ~seq) ++corrupt;
    if (seq != expected) ++out_of_order;
    if (expected == 0) first_s = monotonic_s();
    last_s = monotonic_s();
    expected = seq + 1;
  }
  const auto status = peer.wait(std::chrono::seconds(30));
  const double span_s = last_s - first_s;
  std::printf(
      "\nthroughput: received %u of %u frames in %.2f s (%.0f frames/s), kernel drops %llu, "
      "gaps %u, corrupt %u; %s\n",
      expected, kFrameCount, span_s, span_s > 0 ? (expected - 1) / span_s : 0.0,
      static_cast<unsigned long long>(port.counters().rx_dropped), out_of_order, corrupt, peer.output().c_str());
  CHECK_TRUE(status.success());
  UNSIGNED_LONGS_EQUAL(kFrameCount, expected);
  UNSIGNED_LONGS_EQUAL(0, out_of_order);
  UNSIGNED_LONGS_EQUAL(0, corrupt);
  UNSIGNED_LONGS_EQUAL(0, port.counters().rx_dropped);
  UNSIGNED_LONGS_EQUAL(kFrameCount, port.counters().rx_frames);
  // The peer really paced at the target rate (not a burst): 10 s within 10 %.
  CHECK(span_s > 0.9 * kSeconds);
}
