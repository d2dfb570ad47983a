// hil_can_peer — the second process of the CAN throughput HIL test.
//
//   hil_can_peer send <interface> <frames_per_s> <count> <id_hex>
//
// Sends <count> frames with id <id_hex>, 8 bytes: a little-endian 32-bit
// sequence number (0, 1, 2, ...) and its bitwise complement, paced at
// <frames_per_s> (absolute-time sleeps every millisecond, so the average
// rate holds even when one wake-up is late). Prints
//   "peer: sent=<n> dropped=<n> seconds=<s> rate=<frames/s>"
// and exits 0 when every frame was sent, 1 otherwise, 2 on bad arguments.
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "coopnav/can/socketcan_port.hpp"

namespace {

std::uint64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL + static_cast<std::uint64_t>(ts.tv_nsec);
}

void sleep_until_ns(std::uint64_t t_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1'000'000'000ULL);
  ts.tv_nsec = static_cast<long>(t_ns % 1'000'000'000ULL);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6 || std::strcmp(argv[1], "send") != 0) {
    std::fprintf(stderr, "usage: hil_can_peer send <interface> <frames_per_s> <count> <id_hex>\n");
    return 2;
  }
  const double rate = std::atof(argv[3]);
  const unsigned long count = std::strtoul(argv[4], nullptr, 10);
  const auto id = static_cast<std::uint32_t>(std::strtoul(argv[5], nullptr, 16));
  if (rate <= 0.0 || count == 0) {
    std::fprintf(stderr, "hil_can_peer: rate and count must be positive\n");
    return 2;
  }
  coopnav::can::SocketCanPort port;
  if (port.open(argv[2]) != coopnav::CanStatus::kOk) {
    std::fprintf(stderr, "hil_can_peer: cannot open %s (errno %d)\n", argv[2], port.last_errno());
    return 1;
  }
  const std::uint64_t start = now_ns();
  unsigned long dropped = 0;
  for (unsigned long seq = 0; seq < count; ++seq) {
    // Frame `seq` is due at start + seq / rate; sleep in 1 ms steps.
    const auto due = start + static_cast<std::uint64_t>(static_cast<double>(seq) * 1e9 / rate);
    if (due > now_ns() + 1'000'000) sleep_until_ns(due);
    coopnav::CanFrame f;
    f.id = id;
    f.dlc = 8;
    const auto s = static_cast<std::uint32_t>(seq);
    for (int b = 0; b < 4; ++b) {
      f.data[b] = static_cast<std::uint8_t>(s >> (8 * b));
      f.data[4 + b] = static_cast<std::uint8_t>(~s >> (8 * b));
    }
    if (port.send(f, 50'000'000) != coopnav::CanStatus::kOk) ++dropped;
  }
  const double seconds = static_cast<double>(now_ns() - start) * 1e-9;
  std::printf("peer: sent=%lu dropped=%lu seconds=%.3f rate=%.0f\n", count - dropped, dropped, seconds,
              static_cast<double>(count) / seconds);
  return dropped == 0 ? 0 : 1;
}
