// HIL: `coopnav run` itself — the exact executable the robot runs — on real
// kernel interfaces: the wheel and pan-tilt boards as coopnav-board
// processes (the firmware cores, POSIX port) on a vcan interface, the two
// cameras as V4L2 loopback devices fed by `coopnav twin --boards none --ir
// none` (the simulator's renders of the humanoid standing 1.2 m ahead on the
// tiled floor, YUYV as a webcam gives it), the humanoid's IRTrans server in
// this process on loopback, candump as the judge of the bus. Inside the
// project's VM where this kernel has neither vcan nor V4L2 (tools/hil-run
// --v4l2): the VM is emulated in software, so these tests judge behaviour and
// ordering, not timing (the loop overruns there; the boards' command
// watchdog is lengthened to 1 s for that reason).
//
// The scene is still (`coopnav twin --boards none --ir none` renders each
// camera once): the boards' plants move the robot in its odometry only. With
// the follower at the configuration's 1.2 m the robot is where it should be
// and stands, so the camera's view and the odometry agree; the Ctrl-C test of
// the wheels uses a follower at 0.9 m instead, which keeps the robot driving
// (it chases a P_D that moves with it) until the stop.
#include <CppUTest/TestHarness.h>

#include <signal.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "can_utils.hpp"
#include "child_process.hpp"
#include "coopnav/ir/irtrans_server.hpp"
#include "coopnav/protocol.hpp"
#include "vcan_interface.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

constexpr int kSkip = 77;  // CTest: skipped (SKIP_RETURN_CODE)

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double realtime_s() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double monotonic_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// The V4L2 loopback device whose card is `label` (tools/vcan-vm --v4l2 names
// them coopnav-twin-0 and -1), or "".
std::string v4l2_device(const std::string& label) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/sys/class/video4linux", ec)) {
    std::string name = read_file(e.path() / "name");
    while (!name.empty() && (name.back() == '\n' || name.back() == ' ')) name.pop_back();
    if (name == label) return "/dev/" + e.path().filename().string();
  }
  return "";
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("config/twin.yaml: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

// One row of a CSV with a header, by column name.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::logic_error("no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  }
};

Csv read_csv(const fs::path& p) {
  Csv c;
  std::istringstream in(read_file(p));
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out(1);
    for (const char ch : l) {
      if (ch == ',') {
        out.emplace_back();
      } else {
        out.back().push_back(ch);
      }
    }
    return out;
  };
  if (std::getline(in, line)) c.header = split(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& f : split(line)) row.push_back(std::strtod(f.c_str(), nullptr));
    if (row.size() == c.header.size()) c.rows.push_back(row);
  }
  return c;
}

// The humanoid's IRTrans server, served on its own thread; every command with
// its CLOCK_MONOTONIC time.
class IrServer {
 public:
  IrServer() : server_(std::make_unique<coopnav::ir::IrTransServer>(0)), port_(server_->port()) { start(); }
  ~IrServer() { stop(); }
  std::uint16_t port() const { return port_; }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
    server_.reset();
  }
  // A new server on the same port (the old one is gone: connections dropped).
  void restart() {
    stop();
    server_ = std::make_unique<coopnav::ir::IrTransServer>(port_);
    start();
  }
  struct Command {
    double t_mono_s;
    coopnav::ir::HumanoidCommand command;
  };
  std::vector<Command> commands() {
    std::lock_guard<std::mutex> g(mutex_);
    return commands_;
  }

 private:
  void start() {
    running_ = true;
    thread_ = std::thread([this] {
      while (running_) {
        server_->poll(20, [this](coopnav::ir::HumanoidCommand c) {
          std::lock_guard<std::mutex> g(mutex_);
          commands_.push_back({monotonic_s(), c});
        });
      }
    });
  }
  std::unique_ptr<coopnav::ir::IrTransServer> server_;
  std::uint16_t port_;
  std::atomic<bool> running_{false};
  std::thread thread_;
  std::mutex mutex_;
  std::vector<Command> commands_;
};

std::int16_t raw_velocity(const coopnav::hil::LoggedFrame& f) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(f.data[0] | (f.data[1] << 8)));
}

bool is_wheel_command(const coopnav::hil::LoggedFrame& f) {
  return (f.id == coopnav::proto::WheelVelocityCmd::kIds[0] || f.id == coopnav::proto::WheelVelocityCmd::kIds[1]) &&
         f.data.size() >= 2;
}

// The rig: vcan, the boards, the twin feeding the cameras, the IRTrans
// server, candump; then `coopnav run` started on it.
class Rig {
 public:
  // follower_m: the distance the robot keeps from the humanoid (the
  // configuration's 1.2 m: the robot starts where it should be).
  explicit Rig(double follower_m = 1.2) {
    floor_dev_ = v4l2_device("coopnav-twin-0");
    marker_dev_ = v4l2_device("coopnav-twin-1");
    if (floor_dev_.empty() || marker_dev_.empty()) {
      std::printf("SKIPPED: no V4L2 loopback devices coopnav-twin-0/1 (run through tools/hil-run --v4l2)\n");
      std::fflush(stdout);
      std::_Exit(kSkip);
    }
    dir_ = fs::temp_directory_path() / ("coopnav_hil_run_" + vcan_.name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::string cfg = read_file(std::string(COOPNAV_CONFIG_DIR) + "/twin.yaml");
    cfg = replace_once(cfg, "  device: /dev/video10", "  device: " + floor_dev_);
    cfg = replace_once(cfg, "  device: /dev/video11", "  device: " + marker_dev_);
    cfg = replace_once(cfg, "  interface: vcan0", "  interface: " + vcan_.name());
    cfg = replace_once(cfg, "  port: 21000", "  port: " + std::to_string(ir_.port()));
    if (follower_m != 1.2)
      cfg = replace_once(cfg, "    distance_m: 1.2", "    distance_m: " + std::to_string(follower_m));
    config_ = dir_ / "twin.yaml";
    std::ofstream(config_) << cfg;

    twin_ = std::make_unique<coopnav::hil::ChildProcess>(
        std::vector<std::string>{COOPNAV_EXE, "twin", "straight5m", "--config", config_.string(), "--boards", "none",
                                 "--ir", "none", "--out", (dir_ / "twin").string(), "--quiet"});
    CHECK_TEXT(twin_->wait_for_output("waiting for the host", 60s), twin_->output().c_str());
    for (const char* node : {"1", "2"}) start_board({"--type", "wheel", "--node", node, "--on-timeout", "brake"});
    start_board({"--type", "pan_tilt"});
    // The judge listens to the host's frames, the e-stop and the boards'
    // heartbeats (kernel filters: the boards' 100 Hz odometry would bury
    // candump in the software-emulated VM, where it then drops frames).
    char filters[160];
    std::snprintf(filters, sizeof filters, "%03X:7FF,%03X:7FF,%03X:7FF,%03X:7FF,%03X:7FF,600:7F0",
                  static_cast<unsigned>(coopnav::proto::WheelVelocityCmd::kIds[0]),
                  static_cast<unsigned>(coopnav::proto::WheelVelocityCmd::kIds[1]),
                  static_cast<unsigned>(coopnav::proto::PanTiltCmd::kId),
                  static_cast<unsigned>(coopnav::proto::HostHeartbeat::kId),
                  static_cast<unsigned>(coopnav::proto::EmergencyStop::kId));
    filters_ = filters;
    dump_ = std::make_unique<coopnav::hil::Candump>(vcan_.name(), filters_);
  }
  ~Rig() {
    run_.reset();
    boards_.clear();
    if (twin_) twin_->stop(2000ms);
    fs::remove_all(dir_);
  }

  void start_board(std::vector<std::string> args) {
    std::vector<std::string> argv{COOPNAV_BOARD_EXE, "--can", vcan_.name(), "--watchdog-ms", "2000",
                                  "--timeout-ms",    "1000"};
    argv.insert(argv.end(), args.begin(), args.end());
    boards_.push_back(std::make_unique<coopnav::hil::ChildProcess>(argv));
  }

  // Starts `coopnav run` and waits until it passed every start-up check.
  void start_run() {
    run_ = std::make_unique<coopnav::hil::ChildProcess>(std::vector<std::string>{
        COOPNAV_EXE, "run", "--config", config_.string(), "--out", (dir_ / "run").string(), "--quiet"});
    CHECK_TEXT(run_->wait_for_output("coopnav run " + config_.string() + ": CAN", 120s), run_->output().c_str());
  }
  // Waits until the loop has found the marker: the humanoid was commanded
  // something other than `stop` (the navigator acts on marker poses only).
  bool wait_for_steering(std::chrono::seconds limit) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < until) {
      for (const auto& c : ir_.commands())
        if (c.command != coopnav::ir::HumanoidCommand::kStop) return true;
      std::this_thread::sleep_for(200ms);
    }
    return false;
  }
  // Waits until candump has seen `count` non-zero wheel commands from the host.
  bool wait_for_moving_wheels(std::size_t count, std::chrono::seconds limit) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < until) {
      std::size_t moving = 0;
      for (const auto& f : dump_->frames())
        if (is_wheel_command(f) && raw_velocity(f) != 0) ++moving;
      if (moving >= count) return true;
      std::this_thread::sleep_for(500ms);
    }
    return false;
  }
  // wait_for_steering or fail with what the run printed and wrote.
  void require_steering(std::chrono::seconds limit) {
    if (wait_for_steering(limit)) return;
    run_->signal(SIGINT);
    run_->wait(60s);
    const std::string why = "the humanoid was never steered within " + std::to_string(limit.count()) +
                            " s\n--- coopnav run:\n" + run_->output() + "\n--- summary.json:\n" +
                            read_file(dir_ / "run" / "summary.json") + "\n--- twin:\n" + twin_->output();
    FAIL(why.c_str());
  }
  // SIGINT, then what a stop by the operator must give: exit 1 and the
  // reason. Returns what the run printed (also printed here).
  std::string stop_by_operator(double& t_signal_mono, double& t_signal_real) {
    const coopnav::hil::ExitStatus st = stop_run(SIGINT, t_signal_mono, t_signal_real);
    const std::string out = run_->output();
    std::printf("\n%s\n", out.c_str());
    CHECK_TEXT(st.exited && st.exit_code == 1, out.c_str());
    STRCMP_CONTAINS("stopped by the operator", out.c_str());
    return out;
  }
  coopnav::hil::ExitStatus stop_run(int sig, double& t_signal_mono, double& t_signal_real) {
    t_signal_mono = monotonic_s();
    t_signal_real = realtime_s();
    run_->signal(sig);
    return run_->wait(120s);
  }

  coopnav::hil::VcanInterface vcan_;
  IrServer ir_;
  std::string floor_dev_, marker_dev_;
  fs::path dir_, config_;
  std::unique_ptr<coopnav::hil::ChildProcess> twin_;
  std::vector<std::unique_ptr<coopnav::hil::ChildProcess>> boards_;
  std::string filters_;
  std::unique_ptr<coopnav::hil::Candump> dump_;
  std::unique_ptr<coopnav::hil::ChildProcess> run_;
};

}  // namespace

TEST_GROUP(RunHil){};

namespace {

// Each wheel's commands on the bus after the signal: the third is zero at the
// latest, and none moves after a zero one. Returns how many moving commands
// each wheel had before the signal (the check means something only then).
std::size_t check_wheels_stop_after(const std::vector<coopnav::hil::LoggedFrame>& frames, double t_sig_real) {
  std::map<std::uint32_t, int> ids;
  for (const auto& f : frames) ++ids[f.id];
  std::printf("candump: %zu frames;", frames.size());
  for (const auto& [id, n] : ids) std::printf(" %03X x%d", static_cast<unsigned>(id), n);
  std::printf("\n");
  std::size_t moving_before = 0;
  int after[2] = {0, 0};
  bool zero_seen[2] = {false, false}, zero_by_third[2] = {false, false}, moving_after_zero = false;
  for (const auto& f : frames) {
    if (!is_wheel_command(f)) continue;
    const int w = f.id == coopnav::proto::WheelVelocityCmd::kIds[0] ? 0 : 1;
    const bool zero = raw_velocity(f) == 0;
    if (f.t_s < t_sig_real) {
      moving_before += zero ? 0 : 1;
      continue;
    }
    ++after[w];
    if (zero) {
      zero_seen[w] = true;
      zero_by_third[w] = zero_by_third[w] || after[w] <= 3;
    } else if (zero_seen[w]) {
      moving_after_zero = true;
    }
  }
  std::printf("wheel commands: %zu moving before the signal; after it %d (left) and %d (right), the first zero %s\n",
              moving_before, after[0], after[1], zero_by_third[0] && zero_by_third[1] ? "within 3" : "LATER");
  CHECK(zero_by_third[0] && zero_by_third[1]);
  CHECK_FALSE(moving_after_zero);
  return moving_before;
}

}  // namespace

// What a person checks on the robot: every device check passes, the marker
// is found where the humanoid stands, the humanoid is steered over IR, the
// boards are commanded on the bus, and Ctrl-C stops it all: wheels at zero on
// the bus within 3 cycles, `stop` to the humanoid, whole output files.
TEST(RunHil, RunsOnRealInterfacesAndCtrlCStopsTheRobotAndTheHumanoid) {
  Rig rig;
  rig.start_run();
  rig.require_steering(90s);
  std::this_thread::sleep_for(5s);
  double t_sig_mono = 0, t_sig_real = 0;
  const std::string out = rig.stop_by_operator(t_sig_mono, t_sig_real);
  CHECK_TEXT(out.find("error:") == std::string::npos, out.c_str());

  // Whole output files, renamed from their temporary names.
  const fs::path run_dir = rig.dir_ / "run";
  CHECK_FALSE(fs::exists(run_dir / "trajectory.csv.part"));
  const std::string summary = read_file(run_dir / "summary.json");
  STRCMP_CONTAINS("\"command\":\"run\"", summary.c_str());
  STRCMP_CONTAINS("\"abort_reason\":\"stopped by the operator", summary.c_str());
  const Csv t = read_csv(run_dir / "trajectory.csv");
  CHECK(t.rows.size() > 20);
  STRCMP_CONTAINS(("\"trajectory_rows\":" + std::to_string(t.rows.size())).c_str(), summary.c_str());

  // The marker where the humanoid stands: 1.2 m straight ahead of the robot.
  // The estimate is the robot's odometry pose composed with the camera's
  // measurement; the robot moved in odometry only (the rendered world stands),
  // so the measurement is taken back out: the humanoid in the robot's frame.
  std::vector<double> dist_err, yaw_err;
  for (const auto& r : t.rows) {
    if (r[t.col("humanoid_est_valid")] != 1.0) continue;
    const double yaw = r[t.col("robot_est_yaw_deg")] * M_PI / 180.0;
    const double dx = r[t.col("humanoid_est_x_m")] - r[t.col("robot_est_x_m")];
    const double dy = r[t.col("humanoid_est_y_m")] - r[t.col("robot_est_y_m")];
    const double fx = std::cos(yaw) * dx + std::sin(yaw) * dy, fy = -std::sin(yaw) * dx + std::cos(yaw) * dy;
    dist_err.push_back(std::hypot(fx - 1.2, fy));
    yaw_err.push_back(
        std::abs(std::remainder(r[t.col("humanoid_est_yaw_deg")] - r[t.col("robot_est_yaw_deg")], 360.0)));
  }
  CHECK_TEXT(dist_err.size() >= 5, "fewer than 5 marker poses");
  std::sort(dist_err.begin(), dist_err.end());
  std::sort(yaw_err.begin(), yaw_err.end());
  const double d50 = dist_err[dist_err.size() / 2], y50 = yaw_err[yaw_err.size() / 2];
  const double d90 = dist_err[dist_err.size() * 9 / 10], y90 = yaw_err[yaw_err.size() * 9 / 10];
  std::printf(
      "marker poses: %zu; error to where the humanoid stands: median %.3f m / %.2f deg, p90 %.3f m / %.2f deg\n",
      dist_err.size(), d50, y50, d90, y90);
  CHECK(d90 <= 0.05);
  CHECK(y90 <= 3.0);

  // IR: the humanoid was steered, and the last command is `stop`, after the signal.
  const auto ir = rig.ir_.commands();
  CHECK(ir.size() >= 2);
  CHECK(ir.back().command == coopnav::ir::HumanoidCommand::kStop);
  CHECK(ir.back().t_mono_s >= t_sig_mono);
  bool steered = false;
  for (const auto& c : ir) steered = steered || c.command != coopnav::ir::HumanoidCommand::kStop;
  CHECK(steered);

  // The bus: wheel and pan-tilt commands from the host, the boards' heartbeats.
  const auto frames = rig.dump_->stop();
  std::size_t pan_tilt = 0, wheel = 0, heartbeats = 0;
  for (const auto& f : frames) {
    pan_tilt += f.id == coopnav::proto::PanTiltCmd::kId ? 1 : 0;
    wheel += is_wheel_command(f) ? 1 : 0;
    heartbeats += f.id == coopnav::proto::Heartbeat::kIds[0] ? 1 : 0;
  }
  std::printf("candump: %zu frames: %zu wheel commands, %zu pan-tilt commands, %zu left-wheel heartbeats\n",
              frames.size(), wheel, pan_tilt, heartbeats);
  CHECK(pan_tilt > 5);
  CHECK(wheel > 10);
  CHECK(heartbeats > 5);
  // The trajectory says the same per cycle: the first aborted cycle commands zero.
  for (const auto& r : t.rows) {
    if (r[t.col("outcome")] != 2.0) continue;
    DOUBLES_EQUAL(0.0, r[t.col("left_cmd_rad_s")], 0.0);
    DOUBLES_EQUAL(0.0, r[t.col("right_cmd_rad_s")], 0.0);
  }
}

namespace {

// The humanoid commands the server received after `t_mono_s`.
std::vector<coopnav::ir::HumanoidCommand> commands_after(IrServer& ir, double t_mono_s) {
  std::vector<coopnav::ir::HumanoidCommand> out;
  for (const auto& c : ir.commands())
    if (c.t_mono_s > t_mono_s) out.push_back(c.command);
  return out;
}

bool contains(const std::vector<coopnav::ir::HumanoidCommand>& v, coopnav::ir::HumanoidCommand c) {
  return std::find(v.begin(), v.end(), c) != v.end();
}

}  // namespace

// Ctrl-C while the robot drives (the follower at 0.9 m: it keeps chasing a
// P_D that moves with it, see the top): the wheels' commands on the bus are
// zero within 3 cycles of the signal.
TEST(RunHil, CtrlCWhileTheRobotDrivesZeroesTheWheelsWithinThreeCycles) {
  Rig rig(0.9);
  rig.start_run();
  const bool driving = rig.wait_for_moving_wheels(40, 120s);
  CHECK_TEXT(driving, rig.run_->output().c_str());
  double t_sig = 0, t_real = 0;
  rig.stop_by_operator(t_sig, t_real);
  std::printf("%s\n", read_file(rig.dir_ / "run" / "summary.json").c_str());
  const std::size_t moving = check_wheels_stop_after(rig.dump_->stop(), t_real);
  CHECK(moving >= 40);
  // The loop's own record: zero commanded from the first aborted cycle, and
  // that cycle within 3 periods of the signal.
  const Csv t = read_csv(rig.dir_ / "run" / "trajectory.csv");
  double first_abort_t = -1;
  for (const auto& r : t.rows) {
    if (r[t.col("outcome")] != 2.0) continue;
    if (first_abort_t < 0) first_abort_t = r[t.col("t_s")];
    DOUBLES_EQUAL(0.0, r[t.col("left_cmd_rad_s")], 0.0);
    DOUBLES_EQUAL(0.0, r[t.col("right_cmd_rad_s")], 0.0);
  }
  CHECK(first_abort_t > 0);
  std::printf("first aborted cycle %.3f s after the signal\n", first_abort_t - t_sig);
}

// A camera that stops delivering (its writer killed): no more marker poses,
// so the humanoid is stopped (ir.tracking_lost_stop), and the capture
// thread's counters say the reads failed.
TEST(RunHil, ACameraThatStopsDeliveringIsAMarkerLostAndAHumanoidStop) {
  Rig rig;
  rig.start_run();
  rig.require_steering(90s);
  const double t_kill = monotonic_s();
  rig.twin_->signal(SIGKILL);
  rig.twin_->wait(5000ms);
  // OpenCV's V4L2 backend gives up a read after 10 s without a frame.
  std::this_thread::sleep_for(14s);
  double t_sig = 0, t_real = 0;
  rig.stop_by_operator(t_sig, t_real);
  // The humanoid stopped after the frames stopped, before the operator's stop.
  std::vector<coopnav::ir::HumanoidCommand> between;
  for (const auto& c : rig.ir_.commands())
    if (c.t_mono_s > t_kill && c.t_mono_s < t_sig) between.push_back(c.command);
  CHECK_TEXT(contains(between, coopnav::ir::HumanoidCommand::kStop), "no `stop` after the camera stopped");
  // No marker pose in the trajectory from 2 s after the kill (frames in flight
  // and the exchange's last frame are used up by then).
  const Csv t = read_csv(rig.dir_ / "run" / "trajectory.csv");
  std::size_t valid_late = 0, rows_late = 0;
  for (const auto& r : t.rows) {
    if (r[t.col("t_s")] < t_kill + 2.0) continue;
    ++rows_late;
    valid_late += r[t.col("humanoid_est_valid")] == 1.0 ? 1 : 0;
  }
  CHECK(rows_late > 10);
  LONGS_EQUAL(0, valid_late);
  const std::string summary = read_file(rig.dir_ / "run" / "summary.json");
  std::printf("%s\n", summary.c_str());
  // Both cameras lost their writer: each capture thread counted failed reads.
  const std::size_t cameras = summary.find("\"cameras\":");
  const std::string cam = summary.substr(cameras, summary.find("\"can\":") - cameras);
  CHECK_TEXT(cam.find("\"read_failures\":0") == std::string::npos, cam.c_str());
}

// A wheel board that dies (its process killed: no more heartbeats): an
// EMERGENCY_STOP on the bus and the mission aborted with the reason.
TEST(RunHil, AKilledWheelBoardIsAnEmergencyStopOnTheBusAndAnAbort) {
  Rig rig;
  rig.start_run();
  rig.require_steering(90s);
  const double t_kill_real = realtime_s();
  rig.boards_[1]->signal(SIGKILL);  // the right wheel
  const coopnav::hil::ExitStatus st = rig.run_->wait(60s);
  const std::string out = rig.run_->output();
  std::printf("\n%s\n", out.c_str());
  CHECK_TEXT(st.exited && st.exit_code == 1, out.c_str());
  STRCMP_CONTAINS("a wheel board sent no heartbeat", out.c_str());
  const auto frames = rig.dump_->stop();
  std::size_t estops = 0;
  for (const auto& f : frames)
    if (f.id == coopnav::proto::EmergencyStop::kId && f.t_s > t_kill_real) ++estops;
  CHECK(estops >= 1);
  STRCMP_CONTAINS("a wheel board sent no heartbeat", read_file(rig.dir_ / "run" / "summary.json").c_str());
}

// The CAN interface down for a moment and up again: the port reopens and the
// mission goes on (shorter than can.heartbeat_timeout_ms with the reopen
// interval, 100 ms, added).
TEST(RunHil, TheCanInterfaceDownBrieflyIsReopenedAndTheMissionGoesOn) {
  Rig rig;
  rig.start_run();
  rig.require_steering(90s);
  rig.vcan_.set_up(false);
  std::this_thread::sleep_for(50ms);
  rig.vcan_.set_up(true);
  rig.dump_->stop();  // candump ends when its interface goes down: a new one
  rig.dump_ = std::make_unique<coopnav::hil::Candump>(rig.vcan_.name(), rig.filters_);
  std::this_thread::sleep_for(5s);
  double t_sig = 0, t_real = 0;
  rig.stop_by_operator(t_sig, t_real);
  const std::string summary = read_file(rig.dir_ / "run" / "summary.json");
  CHECK_TEXT(summary.find("\"reopens\":0") == std::string::npos, summary.c_str());
  // The bus carried the host's commands again after it came back.
  std::size_t late = 0;
  for (const auto& f : rig.dump_->stop()) late += is_wheel_command(f) ? 1 : 0;
  CHECK(late > 5);
}

// Down for longer than the heartbeat timeout: the documented rule is an
// abort (the boards are not heard), with an EMERGENCY_STOP once the bus is back.
TEST(RunHil, TheCanInterfaceDownForLongerThanTheHeartbeatTimeoutAborts) {
  Rig rig;
  rig.start_run();
  rig.require_steering(90s);
  rig.vcan_.set_up(false);
  std::this_thread::sleep_for(1500ms);
  rig.vcan_.set_up(true);
  const coopnav::hil::ExitStatus st = rig.run_->wait(60s);
  const std::string out = rig.run_->output();
  std::printf("\n%s\n", out.c_str());
  CHECK_TEXT(st.exited && st.exit_code == 1, out.c_str());
  STRCMP_CONTAINS("a wheel board sent no heartbeat", out.c_str());
}

// The IRTrans server killed and started again: the link reconnects, the
// humanoid is commanded again, the mission goes on (shorter than
// ir.server_lost_abort_ms).
TEST(RunHil, TheIrServerKilledAndRestartedIsReconnected) {
  Rig rig;
  rig.start_run();
  rig.require_steering(90s);
  rig.ir_.stop();
  std::this_thread::sleep_for(2s);
  const double t_back = monotonic_s();
  rig.ir_.restart();
  std::this_thread::sleep_for(6s);
  double t_sig = 0, t_real = 0;
  rig.stop_by_operator(t_sig, t_real);
  const std::string summary = read_file(rig.dir_ / "run" / "summary.json");
  CHECK_TEXT(summary.find("\"reconnects\":0") == std::string::npos, summary.c_str());
  const auto after = commands_after(rig.ir_, t_back);
  CHECK(after.size() >= 2);  // the reconnect's command and the final `stop`
  CHECK(after.back() == coopnav::ir::HumanoidCommand::kStop);
}

// `coopnav run` killed (SIGKILL: no stop cycles, no `stop`) while the robot
// drives: the wheel boards' own command watchdogs take over. Each reports
// TIMEOUT in its heartbeat (State, bits 0-2) within its watchdog (1 s in this
// rig, lengthened for the emulated VM; 100 ms by default) plus one
// heartbeat period, and never before the kill.
TEST(RunHil, SigkillOfTheHostLeavesTheWheelsToTheBoardsWatchdogs) {
  Rig rig(0.9);
  rig.start_run();
  CHECK_TEXT(rig.wait_for_moving_wheels(40, 120s), rig.run_->output().c_str());
  const double t_kill = realtime_s();
  rig.run_->signal(SIGKILL);
  rig.run_->wait(10s);
  std::this_thread::sleep_for(3s);
  constexpr std::uint8_t kTimeout = 3;  // VAL_ ... State 3 "TIMEOUT" (protocols/coopnav.dbc)
  double first_timeout[2] = {-1, -1};
  bool timeout_before_kill = false;
  for (const auto& f : rig.dump_->stop()) {
    const int w = f.id == coopnav::proto::Heartbeat::kIds[0] ? 0 : f.id == coopnav::proto::Heartbeat::kIds[1] ? 1 : -1;
    if (w < 0 || f.data.empty() || (f.data[0] & 0x7) != kTimeout) continue;
    if (f.t_s < t_kill) timeout_before_kill = true;
    if (f.t_s >= t_kill && first_timeout[w] < 0) first_timeout[w] = f.t_s - t_kill;
  }
  std::printf("wheel boards in TIMEOUT %.3f s (left) and %.3f s (right) after the host was killed\n", first_timeout[0],
              first_timeout[1]);
  CHECK_FALSE(timeout_before_kill);
  for (const double t : first_timeout) {
    CHECK(t >= 0.0);
    CHECK(t <= 1.0 + 0.1 + 0.3);  // watchdog + one heartbeat period + the emulator's scheduling
  }
  // Nothing was renamed: the killed run leaves its trajectory in .part, whole rows.
  const Csv t = read_csv(rig.dir_ / "run" / "trajectory.csv.part");
  CHECK_FALSE(fs::exists(rig.dir_ / "run" / "trajectory.csv"));
  CHECK(t.header.size() == 24);  // trajectory_header(false): with the pose filter's three humanoid_filt_* columns
  std::printf("trajectory.csv.part after SIGKILL: %zu whole rows\n", t.rows.size());
}

// A babbling node: two cangen processes flooding the bus with frames that
// fail the protocol's checks — an unknown id of the highest priority after
// the e-stop (0x003, 8 bytes) and the left wheel's odometry id with a wrong
// length (0x181, 2 bytes) — 4000 frames/s each asked (about a 1 Mbit/s bus
// between them; the emulated VM delivers what it can). The loop counts and
// drops them and acts on none: no e-stop, no odometry from them (the
// estimate stays on the straight line), the mission goes on to the operator's stop.
TEST(RunHil, ABabblingNodeIsCountedAndIgnored) {
  Rig rig;
  rig.start_run();
  rig.require_steering(90s);
  {
    coopnav::hil::ChildProcess unknown({"cangen", rig.vcan_.name(), "-g", "0.25", "-I", "3", "-L", "8", "-D", "r"});
    coopnav::hil::ChildProcess bad_odometry(
        {"cangen", rig.vcan_.name(), "-g", "0.25", "-I", "181", "-L", "2", "-D", "r"});
    std::this_thread::sleep_for(8s);
  }
  std::this_thread::sleep_for(2s);
  double t_sig = 0, t_real = 0;
  rig.stop_by_operator(t_sig, t_real);
  const std::string summary = read_file(rig.dir_ / "run" / "summary.json");
  std::printf("%s\n", summary.c_str());
  STRCMP_CONTAINS("\"estops_sent\":0", summary.c_str());
  const std::size_t at = summary.find("\"frames_rejected\":");
  CHECK(at != std::string::npos);
  const double rejected = std::strtod(summary.c_str() + at + 18, nullptr);
  std::printf("frames rejected by the loop: %.0f\n", rejected);
  CHECK(rejected > 1000);
  // Its odometry took nothing from the babbler: random left-wheel ticks
  // would turn the estimate off the mission's straight line. (The robot may
  // follow the humanoid meanwhile: the follower steers on the filtered pose,
  // which walks with the IR command in force.)
  const Csv t = read_csv(rig.dir_ / "run" / "trajectory.csv");
  const auto& last = t.rows.back();
  CHECK(std::abs(last[t.col("robot_est_y_m")]) < 0.05);
  CHECK(std::abs(last[t.col("robot_est_yaw_deg")]) < 5.0);
  CHECK(last[t.col("robot_est_x_m")] < 1.0);
}
