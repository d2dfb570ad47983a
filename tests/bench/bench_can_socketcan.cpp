// bench_can_socketcan — what SocketCanPort costs over the bare kernel API.
//
// On a vcan interface it creates itself (re-running inside the QEMU VM of
// tools/vcan-vm when this kernel has no vcan), it measures, for
// SocketCanPort and for the reference (raw CAN_RAW sockets: write() and a
// blocking read(), no poll, no control messages):
//   capacity  frames/s one thread sends as fast as the kernel accepts while
//             another thread receives, kFramesCapacity frames (loss reported);
//   latency   send-to-receive time of kLatencySamples single frames
//             (CLOCK_MONOTONIC before send() to after receive() returns),
//             percentiles p50/p90/p99/p99.9/max;
// and prints the ratio port/reference for each. Under software emulation
// (the VM) absolute figures are those of the emulated CPU.
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "coopnav/can/socketcan_port.hpp"
#include "vcan_interface.hpp"

namespace {

constexpr std::uint32_t kFramesCapacity = 200'000;
constexpr std::size_t kLatencySamples = 20'000;
constexpr int kReceiveBufferBytes = 4 << 20;

std::uint64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL + static_cast<std::uint64_t>(ts.tv_nsec);
}

// ----------------------------------------------------------- two transports

// The reference: a raw CAN_RAW socket, blocking, no extras.
class RawSocket {
 public:
  explicit RawSocket(const std::string& ifname) {
    fd_ = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd_ < 0) throw std::runtime_error("socket(PF_CAN): " + std::string(std::strerror(errno)));
    const int size = kReceiveBufferBytes;
    if (setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &size, sizeof(size)) != 0) {
      setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &size, sizeof(size));
    }
    const timeval give_up{2, 0};  // a lost last frame must not block read() for ever
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &give_up, sizeof(give_up));
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = static_cast<int>(if_nametoindex(ifname.c_str()));
    if (bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
      throw std::runtime_error("bind " + ifname + ": " + std::strerror(errno));
    }
  }
  ~RawSocket() { close(fd_); }
  RawSocket(const RawSocket&) = delete;
  RawSocket& operator=(const RawSocket&) = delete;
  bool send(std::uint32_t seq) {
    can_frame f{};
    f.can_id = 0x181;
    f.len = 8;
    std::memcpy(f.data, &seq, sizeof(seq));
    for (;;) {
      if (write(fd_, &f, sizeof(f)) == static_cast<ssize_t>(sizeof(f))) return true;
      if (errno != ENOBUFS && errno != EAGAIN && errno != EINTR) return false;
      usleep(100);
    }
  }
  bool receive(std::uint32_t& seq) {
    can_frame f{};
    if (read(fd_, &f, sizeof(f)) != static_cast<ssize_t>(sizeof(f))) return false;
    std::memcpy(&seq, f.data, sizeof(seq));
    return true;
  }
  std::uint64_t dropped() const { return 0; }

 private:
  int fd_ = -1;
};

class Port {
 public:
  explicit Port(const std::string& ifname) {
    coopnav::can::SocketCanConfig config;
    config.receive_buffer_bytes = kReceiveBufferBytes;
    if (port_.open(ifname.c_str(), config) != coopnav::CanStatus::kOk) {
      throw std::runtime_error("SocketCanPort::open " + ifname + " failed");
    }
  }
  bool send(std::uint32_t seq) {
    coopnav::CanFrame f;
    f.id = 0x181;
    f.dlc = 8;
    std::memcpy(f.data, &seq, sizeof(seq));
    return port_.send(f, 1'000'000'000ULL) == coopnav::CanStatus::kOk;
  }
  bool receive(std::uint32_t& seq) {
    coopnav::CanFrame f;
    if (port_.receive(f, 2'000'000'000ULL) != coopnav::CanStatus::kOk) return false;
    std::memcpy(&seq, f.data, sizeof(seq));
    return true;
  }
  std::uint64_t dropped() const { return port_.counters().rx_dropped; }

 private:
  coopnav::can::SocketCanPort port_;
};

// ----------------------------------------------------------- measurements

struct Capacity {
  double frames_per_s = 0;
  std::uint32_t received = 0;
};

template <typename T>
Capacity measure_capacity(const std::string& ifname) {
  T tx(ifname);
  T rx(ifname);
  std::atomic<std::uint32_t> received{0};
  std::thread receiver([&] {
    std::uint32_t seq = 0;
    std::uint32_t n = 0;
    while (n < kFramesCapacity && rx.receive(seq)) {
      ++n;
      if (seq + 1 == kFramesCapacity) break;
    }
    received = n;
  });
  const std::uint64_t start = now_ns();
  for (std::uint32_t i = 0; i < kFramesCapacity; ++i) tx.send(i);
  receiver.join();
  const double seconds = static_cast<double>(now_ns() - start) * 1e-9;
  return Capacity{received / seconds, received};
}

struct Latency {
  double p50_us = 0, p90_us = 0, p99_us = 0, p999_us = 0, max_us = 0;
};

template <typename T>
Latency measure_latency(const std::string& ifname) {
  T tx(ifname);
  T rx(ifname);
  std::vector<double> us;
  us.reserve(kLatencySamples);
  for (std::size_t i = 0; i < kLatencySamples; ++i) {
    const std::uint64_t t0 = now_ns();
    tx.send(static_cast<std::uint32_t>(i));
    std::uint32_t seq = 0;
    if (!rx.receive(seq)) break;
    us.push_back(static_cast<double>(now_ns() - t0) * 1e-3);
  }
  std::sort(us.begin(), us.end());
  const auto at = [&](double q) {
    return us.empty() ? 0.0 : us[static_cast<std::size_t>(q * static_cast<double>(us.size() - 1))];
  };
  return Latency{at(0.50), at(0.90), at(0.99), at(0.999), us.empty() ? 0.0 : us.back()};
}

void print_latency(const char* who, const Latency& l) {
  std::printf("latency_%s_us: p50 %.1f  p90 %.1f  p99 %.1f  p99.9 %.1f  max %.1f\n", who, l.p50_us, l.p90_us, l.p99_us,
              l.p999_us, l.max_us);
}

bool kernel_has_vcan() {
  try {
    coopnav::hil::VcanInterface probe;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

int main(int argc, char** argv) {
  (void)argc;
  if (!kernel_has_vcan()) {
    if (std::getenv("COOPNAV_IN_VCAN_VM") != nullptr) {
      std::fprintf(stderr, "bench_can_socketcan: no vcan even inside the VM\n");
      return 1;
    }
    std::printf("bench_can_socketcan: this kernel has no vcan; running inside the QEMU VM (software emulation)\n");
    std::fflush(stdout);
    execl(COOPNAV_VCAN_VM, COOPNAV_VCAN_VM, "--cache", COOPNAV_VCAN_VM_CACHE, "--no-vcan", "--timeout", "600", "--",
          argv[0], static_cast<char*>(nullptr));
    std::perror("bench_can_socketcan: exec tools/vcan-vm");
    return 1;
  }
  coopnav::hil::VcanInterface vcan;
  std::printf("bench_can_socketcan on %s (%s)\n", vcan.c_name(),
              std::getenv("COOPNAV_IN_VCAN_VM") != nullptr ? "inside the QEMU VM, software emulation" : "host kernel");
  const Capacity raw_cap = measure_capacity<RawSocket>(vcan.name());
  const Capacity port_cap = measure_capacity<Port>(vcan.name());
  std::printf("capacity_raw_frames_per_s: %.0f (received %u of %u)\n", raw_cap.frames_per_s, raw_cap.received,
              kFramesCapacity);
  std::printf("capacity_port_frames_per_s: %.0f (received %u of %u)\n", port_cap.frames_per_s, port_cap.received,
              kFramesCapacity);
  std::printf("capacity_ratio_port_vs_raw: %.2f\n", port_cap.frames_per_s / raw_cap.frames_per_s);
  const Latency raw_lat = measure_latency<RawSocket>(vcan.name());
  const Latency port_lat = measure_latency<Port>(vcan.name());
  print_latency("raw", raw_lat);
  print_latency("port", port_lat);
  std::printf("latency_p50_ratio_port_vs_raw: %.2f\n", port_lat.p50_us / raw_lat.p50_us);
  std::printf("latency_p99_ratio_port_vs_raw: %.2f\n", port_lat.p99_us / raw_lat.p99_us);
  return 0;
}
