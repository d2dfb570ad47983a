// `coopnav run --config FILE` start-up errors, run as the built executable on
// variants of config/robot.yaml in a temporary folder. This machine has no
// camera and no CAN in the kernel, so every device check fails here; each
// test asserts the exit status 2 and the one line per failure that names the
// key / device / interface / server, and that a reachable IRTrans server
// (in-process) passes its check. No hardware needed.
#include <CppUTest/TestHarness.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "coopnav/ir/irtrans_server.hpp"
#include "coopnav/ir/tcp.hpp"

#include "temp_files.hpp"

namespace {

using coopnav::test::read_text;
using coopnav::test::TempDir;
using coopnav::test::write_text;

namespace fs = std::filesystem;

// Replaces the one occurrence of `from` in `text`; fails the test if absent.
std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const std::size_t pos = text.find(from);
  if (pos == std::string::npos || text.find(from, pos + 1) != std::string::npos) {
    throw std::logic_error("robot.yaml: '" + from + "' not found exactly once");
  }
  return text.replace(pos, from.size(), to);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty()) lines.push_back(l);
  }
  return lines;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

struct Run {
  int status = -1;
  std::string out, err;
};

Run run_coopnav(const TempDir& dir, const std::string& args) {
  const std::string out = dir.path() + "/stdout.txt", err = dir.path() + "/stderr.txt";
  const std::string cmd = std::string("'") + COOPNAV_EXE + "' run " + args + " >'" + out + "' 2>'" + err + "'";
  const int raw = std::system(cmd.c_str());
  Run r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

const std::string kRobot = std::string(COOPNAV_CONFIG_DIR) + "/robot.yaml";

struct Variant {
  std::string floor_device = "/dev/video0";
  std::string marker_device = "/dev/video1";
  std::string can_interface = "can0";
  std::uint16_t ir_port = 21000;
};

// config/robot.yaml with the devices, the CAN interface and the IRTrans
// server (on 127.0.0.1) replaced.
std::string write_variant(const TempDir& dir, const Variant& v) {
  std::string t = read_text(kRobot);
  t = replace_once(t, "device: /dev/video0", "device: " + v.floor_device);
  t = replace_once(t, "device: /dev/video1", "device: " + v.marker_device);
  t = replace_once(t, "interface: can0", "interface: " + v.can_interface);
  t = replace_once(t, "host: 192.168.1.50", "host: 127.0.0.1");
  t = replace_once(t, "port: 21000", "port: " + std::to_string(v.ir_port));
  const std::string path = dir.path() + "/robot.yaml";
  write_text(path, t);
  return path;
}

// A local port on which nothing listens (a server's port, taken away).
std::uint16_t closed_port(coopnav::ir::IrTransServer& server) {
  server.set_available(false);
  return server.port();
}

}  // namespace

TEST_GROUP(CmdRun){};

TEST(CmdRun, EveryMissingDeviceIsOneLineNamingItAndExitTwo) {
  TempDir dir;
  coopnav::ir::IrTransServer server;
  Variant v;
  v.floor_device = "/dev/nonexistent";
  v.marker_device = "/dev/nonexistent_marker";
  v.can_interface = "nocan7";
  v.ir_port = closed_port(server);
  const Run r = run_coopnav(dir, "--quiet --out '" + dir.path() + "/out' --config '" + write_variant(dir, v) + "'");
  LONGS_EQUAL(2, r.status);
  const std::vector<std::string> lines = lines_of(r.err);
  LONGS_EQUAL_TEXT(4, lines.size(), r.err.c_str());
  CHECK_TEXT(contains(lines[0], "camera_floor.device '/dev/nonexistent': does not exist"), lines[0].c_str());
  CHECK_TEXT(contains(lines[1], "camera_marker.device '/dev/nonexistent_marker': does not exist"), lines[1].c_str());
  CHECK_TEXT(contains(lines[2], "CAN") && contains(lines[2], "'nocan7'"), lines[2].c_str());
  CHECK_TEXT(contains(lines[3], "IRTrans server at 127.0.0.1:" + std::to_string(v.ir_port)), lines[3].c_str());
  for (const std::string& l : lines) CHECK_TEXT(l.rfind("coopnav run: error: ", 0) == 0, l.c_str());
  // Nothing was run: no trajectory, no summary.
  CHECK_FALSE(fs::exists(dir.path() + "/out/trajectory.csv"));
  CHECK_FALSE(fs::exists(dir.path() + "/out/summary.json"));
}

TEST(CmdRun, ReachableIrServerPassesItsCheckAndGetsStop) {
  TempDir dir;
  coopnav::ir::IrTransServer server;
  std::atomic<bool> done{false};
  std::atomic<int> stops{0};
  std::thread serve([&] {
    while (!done.load()) {
      server.poll(5, [&](coopnav::ir::HumanoidCommand c) {
        if (c == coopnav::ir::HumanoidCommand::kStop) stops.fetch_add(1);
      });
    }
  });
  Variant v;
  v.floor_device = "/dev/nonexistent";
  v.can_interface = "vcan9";
  v.ir_port = server.port();
  const Run r = run_coopnav(dir, "--quiet --config '" + write_variant(dir, v) + "'");
  done.store(true);
  serve.join();
  LONGS_EQUAL(2, r.status);
  const std::vector<std::string> lines = lines_of(r.err);
  // The floor camera, the marker camera (/dev/video1: no camera here), CAN; not IR.
  LONGS_EQUAL_TEXT(3, lines.size(), r.err.c_str());
  CHECK_TEXT(contains(lines[0], "camera_floor.device '/dev/nonexistent'"), lines[0].c_str());
  CHECK_TEXT(contains(lines[1], "camera_marker.device '/dev/video1'"), lines[1].c_str());
  CHECK_TEXT(contains(lines[2], "'vcan9'"), lines[2].c_str());
  CHECK_FALSE(contains(r.err, "IRTrans"));
  CHECK(stops.load() >= 1);  // start() had its `stop` acknowledged
}

TEST(CmdRun, BadKeyIsOneLineNamingFileAndKey) {
  TempDir dir;
  const std::string path = dir.path() + "/robot.yaml";
  write_text(path, replace_once(read_text(kRobot), "  period_ms: 20\n", "  period_ms: 20\n  bogus_key: 1\n"));
  const Run r = run_coopnav(dir, "--config '" + path + "'");
  LONGS_EQUAL(2, r.status);
  const std::vector<std::string> lines = lines_of(r.err);
  LONGS_EQUAL_TEXT(1, lines.size(), r.err.c_str());
  CHECK_TEXT(contains(lines[0], path + ":7:") && contains(lines[0], "bogus_key"), lines[0].c_str());
}

TEST(CmdRun, SimulationInterfaceIsRefusedForRealHardware) {
  TempDir dir;
  Variant v;
  v.can_interface = "inprocess";
  const std::string path = write_variant(dir, v);
  const Run r = run_coopnav(dir, "--config '" + path + "'");
  LONGS_EQUAL(2, r.status);
  const std::vector<std::string> lines = lines_of(r.err);
  LONGS_EQUAL_TEXT(1, lines.size(), r.err.c_str());
  CHECK_TEXT(contains(lines[0], "key 'can.interface'"), lines[0].c_str());
}

TEST(CmdRun, MissingFileAndUsageErrorsExitTwo) {
  TempDir dir;
  const Run missing = run_coopnav(dir, "--config '" + dir.path() + "/absent.yaml'");
  LONGS_EQUAL(2, missing.status);
  LONGS_EQUAL_TEXT(1, lines_of(missing.err).size(), missing.err.c_str());
  CHECK_TEXT(contains(missing.err, dir.path() + "/absent.yaml: cannot read"), missing.err.c_str());

  const Run no_config = run_coopnav(dir, "");
  LONGS_EQUAL(2, no_config.status);
  CHECK_TEXT(contains(no_config.err, "--config FILE is required"), no_config.err.c_str());
  const Run unknown = run_coopnav(dir, "--config x --bogus");
  LONGS_EQUAL(2, unknown.status);
  CHECK_TEXT(contains(unknown.err, "'--bogus'"), unknown.err.c_str());
}

TEST(CmdRun, HelpDescribesOptionsAndExitStatus) {
  TempDir dir;
  const Run r = run_coopnav(dir, "--help");
  LONGS_EQUAL(0, r.status);
  CHECK(contains(
      r.out, "usage: coopnav run --config FILE [--out DIR] [--record FILE.mcap] [--foxglove [ADDR:]PORT] [--quiet]"));
  CHECK(contains(r.out, "--record FILE  also record the run to FILE in MCAP"));
  CHECK(contains(r.out, "SIGINT/SIGTERM"));
  CHECK(contains(r.out, "Exit status: 0 mission completed, 1 mission aborted"));
  CHECK(r.err.empty());
}

// Ctrl-C while start-up waits for an IRTrans server that accepted the
// connection and says nothing: the wait ends at once ("interrupted"), not at
// the reply deadline ("did not answer ... within 1000 ms"), and nothing starts.
TEST(CmdRun, CtrlCWhileWaitingForTheIrServerEndsStartUp) {
  TempDir dir;
  std::uint16_t port = 0;
  coopnav::ir::TcpResult listener = coopnav::ir::tcp_listen_loopback(0, port);
  CHECK_TRUE(listener.fd.valid());
  Variant v;
  v.ir_port = port;
  const std::string config = write_variant(dir, v);
  const std::string err = dir.path() + "/stderr.txt";
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDERR_FILENO);
    ::execl(COOPNAV_EXE, COOPNAV_EXE, "run", "--config", config.c_str(), "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait for the connection (the exchange is then in flight), then Ctrl-C.
  coopnav::ir::Fd client;
  for (int i = 0; i < 1000 && !client.valid(); ++i) {
    client = coopnav::ir::Fd(::accept4(listener.fd.get(), nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK));
    if (!client.valid()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  CHECK_TRUE(client.valid());
  ::kill(pid, SIGINT);
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  const std::string e = read_text(err);
  LONGS_EQUAL_TEXT(2, WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, e.c_str());
  CHECK_TEXT(contains(e, "to acknowledge `stop`: interrupted"), e.c_str());
  CHECK_TEXT(contains(e, "interrupted (SIGINT/SIGTERM) during start-up: not started"), e.c_str());
  CHECK_TEXT(!contains(e, "did not answer"), e.c_str());
}
