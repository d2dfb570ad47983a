// Writes the binary seed inputs of tests/fuzz/corpus (the text seeds are
// copies of config/*.yaml and tools/scenarios/*.yaml):
//   - CAN frame sequences in the byte format of fuzz_support.hpp's
//     frame_from(), made with the generated codec (protocols/coopnav.dbc) as
//     the host and the boards send them;
//   - real rendered frames of the simulator: the floor camera (PGM, gray) and
//     the marker camera (PPM at half size, BGR stored as PPM's RGB) of
//     tools/scenarios/straight5m.yaml, at a few robot poses.
// Run once by hand when the formats change (tools/fuzz --help says how):
//   build/fuzz/tests/fuzz/make_seeds SOURCE_DIR
// Harness code (preset fuzz): allocates, throws.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "coopnav/protocol.hpp"
#include "coopnav/sim/floor_camera.hpp"
#include "coopnav/sim/world.hpp"
#include "coopnav/sim/world_spec.hpp"

using namespace coopnav;

namespace {

std::filesystem::path g_root;

void write(const std::string& target, const std::string& name, const std::vector<std::uint8_t>& bytes) {
  const std::filesystem::path dir = g_root / "tests/fuzz/corpus" / target;
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  std::printf("%s/%s: %zu bytes\n", target.c_str(), name.c_str(), bytes.size());
}

// frame_from()'s shape 0: a table row and its DLC, then 8 data bytes.
void put(std::vector<std::uint8_t>& out, const CanFrame& f) {
  std::size_t row = 0;
  while (row < proto::kMessageCount && proto::kMessages[row].id != f.id) ++row;
  if (row == proto::kMessageCount) throw std::runtime_error("frame not in the table");
  out.push_back(0);
  out.push_back(static_cast<std::uint8_t>(row));
  for (std::uint8_t b : f.data) out.push_back(b);
}

// `count` taken modulo 2^24 into the signal's signed range, as a board sends it.
CanFrame odometry(std::uint8_t node, std::int64_t count, std::uint8_t sequence, float velocity) {
  constexpr std::int64_t kModulus = std::int64_t{1} << 24;
  proto::WheelOdometry m;
  m.encoder_count = static_cast<std::int32_t>(((count + kModulus / 2) % kModulus + kModulus) % kModulus - kModulus / 2);
  m.sequence = sequence;
  m.measured_velocity_rad_s = velocity;
  m.pwm_duty = 0.3F;
  m.state = proto::BoardState::kRunning;
  CanFrame f;
  if (encode(m, node, f) != proto::EncodeStatus::kOk) throw std::runtime_error("odometry");
  return f;
}

CanFrame heartbeat(std::uint8_t node) {
  proto::Heartbeat m;
  m.state = proto::BoardState::kRunning;
  m.uptime_s = 12.5;
  CanFrame f;
  if (encode(m, node, f) != proto::EncodeStatus::kOk) throw std::runtime_error("heartbeat");
  return f;
}

CanFrame pan_tilt_status(float pan, float tilt) {
  proto::PanTiltStatus m;
  m.pan_commanded_rad = m.pan_current_rad = pan;
  m.tilt_commanded_rad = m.tilt_current_rad = tilt;
  m.state = proto::BoardState::kRunning;
  CanFrame f;
  if (encode(m, f) != proto::EncodeStatus::kOk) throw std::runtime_error("pan_tilt status");
  return f;
}

CanFrame velocity_cmd(std::uint8_t node, float v, std::uint8_t counter) {
  proto::WheelVelocityCmd m;
  m.velocity_setpoint_rad_s = v;
  m.counter = counter;
  CanFrame f;
  if (encode(m, node, f) != proto::EncodeStatus::kOk) throw std::runtime_error("velocity");
  return f;
}

CanFrame pan_tilt_cmd(float pan, float tilt) {
  proto::PanTiltCmd m;
  m.pan_angle_rad = pan;
  m.tilt_angle_rad = tilt;
  CanFrame f;
  if (encode(m, f) != proto::EncodeStatus::kOk) throw std::runtime_error("pan_tilt cmd");
  return f;
}

CanFrame host_heartbeat(std::uint8_t counter) {
  proto::HostHeartbeat m;
  m.host_state = proto::HostState::kRunning;
  m.counter = counter;
  CanFrame f;
  if (encode(m, f) != proto::EncodeStatus::kOk) throw std::runtime_error("host heartbeat");
  return f;
}

CanFrame estop() {
  proto::EmergencyStop m;
  m.reason = proto::StopReason::kOperator;
  CanFrame f;
  encode(m, f);
  return f;
}

CanFrame clear(std::uint8_t mask) {
  proto::ClearErrors m;
  m.node_mask = mask;
  CanFrame f;
  encode(m, f);
  return f;
}

void can_seeds() {
  // The host's receive side: what the three boards send over a few cycles.
  std::vector<std::uint8_t> rx{0};
  std::vector<std::uint8_t> link{0xD0, 0x07};  // ticks_per_rev 2000
  for (std::uint8_t cycle = 0; cycle < 6; ++cycle) {
    const std::vector<CanFrame> frames = {
        odometry(1, 8'388'000 + cycle * 300, cycle, 1.5F), odometry(2, -200 - cycle * 280, cycle, -1.4F),
        pan_tilt_status(0.1F * cycle, -0.2F), heartbeat(static_cast<std::uint8_t>(1 + cycle % 3))};
    link.push_back(static_cast<std::uint8_t>(0x40 | (cycle % 2 != 0 ? 0x20 : 0) | frames.size()));
    for (const CanFrame& f : frames) {
      put(rx, f);
      put(link, f);
    }
    link.push_back(static_cast<std::uint8_t>(cycle * 17));  // the drain's time step
    if (cycle % 2 != 0) {                                   // step 6's values: wheels, pan-tilt, states
      for (float v : {1.0F, -1.0F, 0.2F, -0.1F}) {
        std::uint8_t b[4];
        std::memcpy(b, &v, 4);
        link.insert(link.end(), b, b + 4);
      }
      link.push_back(1);
      link.push_back(1);
    }
  }
  write("protocol_rx_filter", "boards-six-cycles", rx);
  write("board_link", "boards-six-cycles", link);
  // The boards' receive side: the host's commands with ticks between them.
  std::vector<std::uint8_t> fw{0};
  const auto tick = [&](int n) {
    fw.push_back(static_cast<std::uint8_t>(0x80 | (n - 1)));
    fw.push_back(3);  // encoder step per tick
  };
  const auto cmd = [&](const CanFrame& f) {
    fw.push_back(0x40);  // inject, then tick once
    put(fw, f);
  };
  for (std::uint8_t i = 0; i < 5; ++i) {
    cmd(host_heartbeat(i));
    cmd(velocity_cmd(1, 2.0F + i, i));
    cmd(velocity_cmd(2, -2.0F - i, i));
    cmd(pan_tilt_cmd(0.3F * i, -0.1F * i));
    tick(20);
  }
  cmd(estop());
  tick(5);
  cmd(clear(0x0E));
  tick(64);
  write("firmware_rx", "host-commands-estop-clear", fw);
}

void write_pnm(const std::string& target, const std::string& name, const cv::Mat& image) {
  const bool colour = image.channels() == 3;
  const std::string header = std::string(colour ? "P6" : "P5") + "\n" + std::to_string(image.cols) + " " +
                             std::to_string(image.rows) + "\n255\n";
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  for (int r = 0; r < image.rows; ++r) {
    const std::uint8_t* p = image.ptr<std::uint8_t>(r);
    for (int c = 0; c < image.cols; ++c) {
      if (colour) {  // BGR -> RGB
        bytes.push_back(p[3 * c + 2]);
        bytes.push_back(p[3 * c + 1]);
        bytes.push_back(p[3 * c]);
      } else {
        bytes.push_back(p[c]);
      }
    }
  }
  write(target, name, bytes);
}

void image_seeds() {
  const sim::WorldScenario ws = sim::load_world_scenario((g_root / "tools/scenarios/straight5m.yaml").string());
  sim::FloorCamera floor(ws.scenario, sim::FloorImageMode::kRayCast);
  cv::Mat gray;
  const Pose2D poses[] = {ws.scenario.robot.start, {0.37, 0.11, 0.3}, {1.05, -0.2, -0.8}};
  for (int i = 0; i < 3; ++i) {
    floor.render(poses[i], 1, gray);
    for (const char* t : {"floor_lines", "floor_observer"})
      write_pnm(t, "sim-floor-" + std::to_string(i) + ".pgm", gray);
  }
  sim::SimWorldOptions options;
  options.irtrans = false;
  sim::SimWorld world(ws, 1, options);
  cv::Mat bgr;
  world.render_marker(bgr);
  // Half size (the corpus stays small; the detector takes any size).
  cv::resize(cv::Mat(bgr), bgr, cv::Size(bgr.cols / 2, bgr.rows / 2), 0, 0, cv::INTER_AREA);
  write_pnm("rhombus_detector", "sim-marker-0.ppm", bgr);
  // The green channel: the red marker dark on a light surround (the gray detector's membership).
  cv::Mat marker_gray;
  cv::extractChannel(bgr, marker_gray, 1);
  write_pnm("rhombus_detector", "sim-marker-green-0.pgm", marker_gray);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds SOURCE_DIR (writes SOURCE_DIR/tests/fuzz/corpus/*)\n");
    return 2;
  }
  g_root = argv[1];
  can_seeds();
  image_seeds();
  return 0;
}
