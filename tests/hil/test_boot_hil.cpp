// HIL: servicing a board over CAN with the real executables on a vcan
// interface. coopnav-bootloader (the bootloader core, POSIX port, file-backed
// flash) is updated by `coopnav flash`, listed by `coopnav boards`, driven by
// velocity commands once booted, configured by `coopnav board-config`, and
// killed with SIGKILL (a power cut) at block boundaries and mid-block of
// updates: each time it must come back in the bootloader with no valid
// application, and the next `coopnav flash` must succeed. Inside the
// project's software-emulated VM: these tests judge behaviour, not timing.
#include <CppUTest/TestHarness.h>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "boot_test_support.hpp"
#include "child_process.hpp"
#include "coopnav/can/socketcan_port.hpp"
#include "coopnav/protocol.hpp"
#include "coopnav/shared/boot_image.hpp"
#include "vcan_interface.hpp"

using namespace coopnav;
using namespace coopnav::hil;
using namespace std::chrono_literals;

namespace {

constexpr std::size_t kImageSize = 16u * 1024u;

struct Files {
  Files() {
    char tmpl[] = "/tmp/coopnav_boot_hil_XXXXXX";
    if (mkdtemp(tmpl) == nullptr) throw std::runtime_error("mkdtemp");
    dir = tmpl;
  }
  ~Files() { std::system(("rm -rf " + dir).c_str()); }
  std::string path(const std::string& name) const { return dir + "/" + name; }
  std::string write_image(const std::string& name, std::uint8_t type, std::uint8_t major, std::uint8_t minor,
                          std::uint32_t seed, std::size_t size = kImageSize) const {
    const auto bytes = test::make_test_image(type, major, minor, size, seed);
    std::ofstream out(path(name), std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return path(name);
  }
  std::string dir;
};

struct Board {
  Board(const VcanInterface& vcan, const Files& files) : vcan_(vcan), files_(files) {}
  void power_on() {
    process = std::make_unique<ChildProcess>(
        std::vector<std::string>{COOPNAV_BOOTLOADER_EXE, "--type", "wheel", "--can", vcan_.name(), "--node", "1",
                                 "--flash", files_.path("flash.bin"), "--config", files_.path("config.bin"),
                                 "--window-ms", "1500", "--watchdog-ms", "5000"});
    if (!process->wait_for_output("coopnav-bootloader: node", 30s)) FAIL("the bootloader did not start");
  }
  void power_cut() {
    std::printf("  --- board output ---\n%s  ---\n", process->output().c_str());
    process->signal(SIGKILL);
    process->wait(10s);
    process.reset();
  }
  std::unique_ptr<ChildProcess> process;

 private:
  const VcanInterface& vcan_;
  const Files& files_;
};

RunResult run_coopnav(const std::vector<std::string>& args, std::chrono::milliseconds timeout = 300s) {
  std::vector<std::string> argv{COOPNAV_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  return run(argv, timeout);
}

bool contains(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

// The row of node 1 in `coopnav boards`.
std::string node1_row(const std::string& output) {
  std::size_t at = output.find("\n1 ");
  if (at == std::string::npos) return "";
  const std::size_t end = output.find('\n', at + 1);
  return output.substr(at + 1, end - at - 1);
}

std::string boards(const VcanInterface& vcan) {
  const RunResult r = run_coopnav({"boards", "--can", vcan.name(), "--window-ms", "1500"});
  std::printf("%s", r.output.c_str());
  return node1_row(r.output);
}

}  // namespace

TEST_GROUP(BootHil){};

TEST(BootHil, FlashBootDriveConfigureAndSurvivePowerCuts) {
  VcanInterface vcan;
  Files files;
  Board board(vcan, files);
  board.power_on();
  // 1. A blank board: in its bootloader, no valid application.
  std::string row = boards(vcan);
  CHECK_TEXT(contains(row, "wheel") && contains(row, "bootloader") && contains(row, "INVALID"), row.c_str());

  // 2. Bad input is refused before anything is erased.
  const std::string pan_tilt = files.write_image("pan_tilt.bin", boot::kBoardPanTilt, 9, 9, 3);
  const std::string big = files.write_image("big.bin", boot::kBoardWheel, 9, 9, 4, boot::kAppCapacity + 2);
  RunResult r = run_coopnav({"flash", "--can", vcan.name(), "--node", "1", pan_tilt});
  std::printf("%s", r.output.c_str());
  LONGS_EQUAL(2, r.status.exit_code);
  CHECK(contains(r.output, "refused, nothing erased") && contains(r.output, "for a pan-tilt board"));
  r = run_coopnav({"flash", "--can", vcan.name(), "--node", "1", big});
  LONGS_EQUAL(2, r.status.exit_code);
  CHECK(contains(r.output, "more than the"));

  // 3. The update with the real executable: verify, boot, then the new version answers.
  const std::string v2 = files.write_image("v2.bin", boot::kBoardWheel, 2, 5, 22);
  r = run_coopnav({"flash", "--can", vcan.name(), "--node", "1", v2});
  std::printf("%s", r.output.c_str());
  CHECK_TEXT(r.status.success(), r.output.c_str());
  CHECK(contains(r.output, "verified, booted"));
  row = boards(vcan);
  CHECK_TEXT(contains(row, "app ") && contains(row, "2.5") && contains(row, "valid"), row.c_str());

  // 4. The booted board is driven: velocity commands, odometry follows.
  {
    can::SocketCanPort port;
    CHECK(port.open(vcan.c_name()) == CanStatus::kOk);
    float velocity = 0.0F;
    const auto start = std::chrono::steady_clock::now();
    std::uint8_t counter = 0;
    while (std::chrono::steady_clock::now() - start < 4s) {
      proto::WheelVelocityCmd cmd;
      cmd.velocity_setpoint_rad_s = 4.0F;
      cmd.counter = counter++;
      CanFrame frame;
      encode(cmd, 1, frame);
      port.send(frame, 10'000'000);
      const auto until = std::chrono::steady_clock::now() + 20ms;
      while (std::chrono::steady_clock::now() < until) {
        if (port.receive(frame, 5'000'000) != CanStatus::kOk) continue;
        proto::WheelOdometry odom;
        std::uint8_t node = 0;
        if (decode(frame, odom, node) == proto::DecodeStatus::kOk && node == 1) velocity = odom.measured_velocity_rad_s;
      }
    }
    std::printf("  driven: 4 rad/s commanded, odometry %.2f rad/s\n", static_cast<double>(velocity));
    CHECK(velocity > 2.0F);
  }

  // 5. Configuration: set, save, reset, read back; then a corrupt page falls back to the defaults.
  r = run_coopnav({"board-config", "--can", vcan.name(), "--node", "1", "set", "kp", "0.2"});
  CHECK_TEXT(r.status.success(), r.output.c_str());
  r = run_coopnav({"board-config", "--can", vcan.name(), "--node", "1", "save"});
  CHECK_TEXT(r.status.success(), r.output.c_str());
  r = run_coopnav({"board-config", "--can", vcan.name(), "--node", "1", "reset"});
  CHECK_TEXT(r.status.success(), r.output.c_str());
  CHECK(board.process->wait_for_output("booting the wheel application", 60s));
  std::this_thread::sleep_for(2s);
  r = run_coopnav({"board-config", "--can", vcan.name(), "--node", "1", "get", "kp"});
  std::printf("%s", r.output.c_str());
  CHECK_TEXT(contains(r.output, "kp = 0.2"), r.output.c_str());
  row = boards(vcan);
  CHECK_TEXT(contains(row, "stored"), row.c_str());
  board.power_cut();
  {
    std::fstream page(files.path("config.bin"), std::ios::in | std::ios::out | std::ios::binary);
    page.seekp(20);
    page.put('\x5A');  // a payload byte: the record's CRC no longer matches
  }
  board.power_on();
  CHECK(board.process->wait_for_output("corrupt, defaults used", 30s));
  CHECK(board.process->wait_for_output("booting the wheel application", 60s));
  std::this_thread::sleep_for(2s);
  r = run_coopnav({"board-config", "--can", vcan.name(), "--node", "1", "get", "kp"});
  CHECK_TEXT(contains(r.output, "kp = 0.125"), r.output.c_str());
  row = boards(vcan);
  CHECK_TEXT(contains(row, "CORRUPT"), row.c_str());

  // 6. Never bricks: SIGKILL during the erase, at block boundaries and mid-block.
  struct Cut {
    const char* where;
    std::uint32_t id_function;  // 0x6C: board answer, 0x69: host data frame, 0x68: host command
    int block;                  // WRITE_BLOCK answer for this block, or DATA frames of this block
    int sequence;               // DATA frame sequence (mid-block)
    std::uint8_t opcode;        // BOOT_CMD opcode
  };
  const Cut cuts[] = {
      {"erase", 0x68, -1, -1, static_cast<std::uint8_t>(proto::BootOpcode::kErase)},
      {"after block 0", 0x6C, 0, -1, 0},
      {"mid block 1", 0x69, 1, 16, 0},
      {"after block 36", 0x6C, 36, -1, 0},
      {"mid block 40", 0x69, 40, 9, 0},
      {"after block 72", 0x6C, 72, -1, 0},
      {"mid block 73", 0x69, 73, 2, 0},
      {"mid block 72", 0x69, 72, 31, 0},
  };
  const std::string v3 = files.write_image("v3.bin", boot::kBoardWheel, 3, 1, 33);
  int tried = 0;
  for (const Cut& cut : cuts) {
    can::SocketCanPort watch;
    CHECK(watch.open(vcan.c_name()) == CanStatus::kOk);
    ChildProcess flash({COOPNAV_EXE, "flash", "--can", vcan.name(), "--node", "1", v3});
    int data_block = 0;
    bool fired = false;
    const auto deadline = std::chrono::steady_clock::now() + 600s;
    while (!fired && std::chrono::steady_clock::now() < deadline) {
      CanFrame frame;
      if (watch.receive(frame, 50'000'000) != CanStatus::kOk) {
        if (flash.wait(0ms).exited) break;
        continue;
      }
      if ((frame.id >> 4) != cut.id_function || (frame.id & 0xF) != 1) continue;
      if (cut.id_function == 0x68) {
        fired = frame.data[0] == cut.opcode;
      } else if (cut.id_function == 0x6C) {
        proto::BootResponse response;
        std::uint8_t node = 0;
        fired = decode(frame, response, node) == proto::DecodeStatus::kOk &&
                response.opcode == proto::BootOpcode::kWriteBlock && response.status == proto::BootStatus::kOk &&
                response.param == cut.block;
      } else {
        if (frame.data[0] == 0 && data_block >= 0) ++data_block;  // sequence 0 starts a block
        fired = data_block - 1 == cut.block && frame.data[0] == cut.sequence;
      }
    }
    CHECK_TEXT(fired, cut.where);
    board.power_cut();
    flash.stop(5s);
    board.power_on();
    row = boards(vcan);
    // A kill that lands before the board erased its first byte (possible for the cut at the ERASE
    // command: the watcher sees the frame when the board does) leaves the old application whole and valid.
    const bool old_intact = cut.id_function == 0x68 && contains(row, "app ") && contains(row, "2.5");
    // A kill that lands late at a cut near the end (the watcher sees the frame; the emulated VM
    // delivers the signal tens of ms later) can find the update finished: the last block, the
    // whole-image CRC and the metadata written. Then the new application is whole and valid.
    const bool new_whole = cut.block >= 72 && contains(row, "app ") && contains(row, "3.1") && contains(row, "valid");
    CHECK_TEXT(old_intact || new_whole || (contains(row, "bootloader") && contains(row, "INVALID")),
               (std::string(cut.where) + ": " + row).c_str());
    ++tried;
    std::printf("  power cut %d (%s): %s\n", tried, cut.where,
                new_whole ? "the update had finished: the new application, whole and valid"
                          : (old_intact ? "before the erase: the old application, whole and valid"
                                        : "back in the bootloader, no valid application"));
    // The next update succeeds and boots (and the next cut starts from a running application).
    r = run_coopnav({"flash", "--can", vcan.name(), "--node", "1", v3});
    CHECK_TEXT(r.status.success(), r.output.c_str());
    row = boards(vcan);
    CHECK_TEXT(contains(row, "app ") && contains(row, "3.1"), (std::string(cut.where) + ": " + row).c_str());
  }
  std::printf("  never-bricks (HIL): %d SIGKILL cut points tried, each followed by a successful update\n", tried);
  board.power_cut();
}
