// `coopnav sim --foxglove` (the built executable) judged by the Foxglove
// WebSocket protocol's own client library: @foxglove/ws-protocol's
// FoxgloveClient connects during the run, lists the channels, subscribes to
// all; every message validates (ajv) against its advertised schema and
// @foxglove/schemas' JSON schema; the camera images decode as JPEG
// (OpenCV's imdecode). Clients that misbehave (text that is not JSON, a
// 100 MB frame, one that never reads) are dropped with a status and the run
// goes on; a port in use is one line and exit 2 at start-up.
#include <CppUTest/TestHarness.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

#include "run_command.hpp"
#include "strict_json.hpp"
#include "temp_files.hpp"

using coopnav::test::JsonValue;
using coopnav::test::read_text;
using coopnav::test::TempDir;

namespace {

// A socket bound to a free loopback port (kept open: the port stays taken while it lives).
struct BoundPort {
  int fd = -1;
  int port = 0;
  explicit BoundPort(bool listen_on) {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) throw std::runtime_error("bind");
    socklen_t n = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
    port = ntohs(a.sin_port);
    if (listen_on) ::listen(fd, 1);
  }
  ~BoundPort() { close(); }
  void close() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

// straight5m with a mission of `metres`: a short run.
std::string write_scenario(const TempDir& dir, const char* metres) {
  std::string t = read_text(std::string(COOPNAV_SCENARIO_DIR) + "/straight5m.yaml");
  const std::string from = "  - straight_m: 5.0";
  const std::size_t at = t.find(from);
  if (at == std::string::npos) throw std::logic_error("straight5m.yaml: no '" + from + "'");
  t.replace(at, from.size(), std::string("  - straight_m: ") + metres);
  const std::string path = dir.path() + "/short.yaml";
  coopnav::test::write_text(path, t);
  return path;
}

double count_of(const JsonValue& counts, const std::string& key) {
  for (std::size_t i = 0; i < counts.keys.size(); ++i) {
    if (counts.keys[i] == key) return counts.items[i].number;
  }
  return 0.0;
}

std::string node(const std::string& args) {
  return std::string("'") + COOPNAV_NODE + "' '" + COOPNAV_LIVE_JUDGE + "' " + args;
}

// `coopnav sim` in the background with the live view on `port`, the clients
// in `clients` (a shell fragment using $PORT) while it runs; returns the
// clients' output, the sim's in sim.log.
std::string run_with_clients(const TempDir& dir, const std::string& scenario, int port, const std::string& clients,
                             int& sim_exit) {
  const std::string cmd = "PORT=" + std::to_string(port) + "; '" + COOPNAV_EXE + "' sim '" + scenario + "' --out '" +
                          dir.path() + "/out' --foxglove 127.0.0.1:$PORT --quiet > '" + dir.path() +
                          "/sim.log' 2>&1 & sim=$!; " + clients + "; wait $sim; echo \"sim_exit=$?\"";
  const coopnav::test::CommandOutput r = coopnav::test::run_command(cmd);
  const std::size_t at = r.output.rfind("sim_exit=");
  if (at == std::string::npos) throw std::runtime_error("no sim_exit in: " + r.output);
  sim_exit = std::stoi(r.output.substr(at + 9));
  return r.output.substr(0, at);
}

}  // namespace

TEST_GROUP(LiveInterop){};

TEST(LiveInterop, AFoxgloveClientListsSubscribesAndEveryMessageMatchesTheSchemas) {
  TempDir dir;
  const std::string scenario = write_scenario(dir, "0.8");
  BoundPort free_port(false);
  const int port = free_port.port;
  free_port.close();
  int sim_exit = -1;
  const std::string out =
      run_with_clients(dir, scenario, port,
                       node("judge $PORT 12 '" + dir.path() + "'") + " > '" + dir.path() + "/judge.json'", sim_exit);
  const std::string sim_log = read_text(dir.path() + "/sim.log");
  CHECK_TEXT(sim_exit == 0 || sim_exit == 1, sim_log.c_str());
  STRCMP_CONTAINS("live view: http://127.0.0.1:", sim_log.c_str());
  const JsonValue r = coopnav::test::parse_json(read_text(dir.path() + "/judge.json"));
  for (std::size_t i = 0; i < r.keys.size(); ++i) CHECK_TEXT(r.keys[i] != "error", r.items[i].text.c_str());
  STRCMP_EQUAL("foxglove.websocket.v1", r.at("protocol").text.c_str());
  STRCMP_EQUAL("coopnav", r.at("serverInfo").at("name").text.c_str());
  LONGS_EQUAL_TEXT(0, r.at("errors").items.size(), "client errors");
  LONGS_EQUAL_TEXT(0, r.at("invalid").items.size(), "messages that fail their schema");
  // The channels: every topic, JSON with jsonschema schemas.
  const JsonValue& channels = r.at("channels");
  std::string topics;
  for (const JsonValue& c : channels.items) {
    STRCMP_EQUAL("json", c.at("encoding").text.c_str());
    STRCMP_EQUAL("jsonschema", c.at("schemaEncoding").text.c_str());
    topics += c.at("topic").text + " ";
  }
  for (const char* t : {"/robot/pose ", "/humanoid/pose ", "/tf ", "/state ", "/log ", "/map ", "/loop/timing ",
                        "/camera/floor ", "/camera/marker ", "/truth/robot/pose ", "/truth/humanoid/pose "}) {
    STRCMP_CONTAINS(t, topics.c_str());
  }
  // Messages arrived on the per-cycle channels, the map, the timing and both cameras, all valid.
  const JsonValue& counts = r.at("counts");
  const JsonValue& checked = r.at("checked");
  for (const char* t : {"/robot/pose", "/tf", "/state", "/map", "/loop/timing", "/camera/floor", "/camera/marker",
                        "/truth/robot/pose"}) {
    CHECK_TEXT(count_of(counts, t) >= 2, t);
    DOUBLES_EQUAL_TEXT(count_of(counts, t), count_of(checked, std::string("own:") + t), 0.0, t);
  }
  for (const char* t : {"/robot/pose", "/tf", "/map", "/camera/floor", "/camera/marker", "/truth/robot/pose"}) {
    DOUBLES_EQUAL_TEXT(count_of(counts, t), count_of(checked, std::string("foxglove:") + t), 0.0, t);
  }
  // Reduced rate: at most one /robot/pose per 40 ms of simulated time (paced at 1x: ~25 Hz).
  CHECK(count_of(counts, "/robot/pose") <= 12 * 26 + 5);
  // At most 10 Hz per camera.
  CHECK(count_of(counts, "/camera/marker") <= 12 * 10 + 2);
  // The images decode as JPEG, at the cameras' sizes.
  const cv::Mat floor = cv::imread(dir.path() + "/camera_floor.jpg", cv::IMREAD_COLOR);
  const cv::Mat marker = cv::imread(dir.path() + "/camera_marker.jpg", cv::IMREAD_COLOR);
  CHECK(!floor.empty());
  CHECK(!marker.empty());
  LONGS_EQUAL(160, floor.cols);
  LONGS_EQUAL(120, floor.rows);
  LONGS_EQUAL(320, marker.cols);
  LONGS_EQUAL(240, marker.rows);
  std::printf(
      "\nlive view: %zu channels; /robot/pose %.0f, /map %.0f, /camera/marker %.0f messages in 12 s, all valid\n",
      channels.items.size(), count_of(counts, "/robot/pose"), count_of(counts, "/map"),
      count_of(counts, "/camera/marker"));
  (void)out;
}

TEST(LiveInterop, ClientsThatMisbehaveAreDroppedWithAStatusAndTheRunGoesOn) {
  TempDir dir;
  const std::string scenario = write_scenario(dir, "2.0");
  BoundPort free_port(false);
  const int port = free_port.port;
  free_port.close();
  int sim_exit = -1;
  const std::string p = dir.path();
  const std::string out =
      run_with_clients(dir, scenario, port,
                       node("garbage $PORT") + " > '" + p + "/garbage.json'; " + node("huge $PORT") + " > '" + p +
                           "/huge.json'; " + node("noread $PORT 10") + " > '" + p + "/noread.json'; " +
                           node("judge $PORT 2 '" + p + "'") + " > '" + p + "/after.json'",
                       sim_exit);
  const std::string sim_log = read_text(p + "/sim.log");
  CHECK_TEXT(sim_exit == 0 || sim_exit == 1, sim_log.c_str());
  for (const char* f : {"garbage", "huge"}) {
    const JsonValue r = coopnav::test::parse_json(read_text(p + "/" + f + ".json"));
    for (std::size_t i = 0; i < r.keys.size(); ++i) CHECK_TEXT(r.keys[i] != "error", r.items[i].text.c_str());
    CHECK_TEXT(r.at("closed").boolean, f);
    bool error_status = false;
    for (const JsonValue& s : r.at("statuses").items) error_status |= s.at("level").number == 2;
    CHECK_TEXT(error_status, f);
  }
  const JsonValue noread = coopnav::test::parse_json(read_text(p + "/noread.json"));
  CHECK_TEXT(noread.at("closed_by_server").boolean, "a client that never reads is dropped");
  // The server went on serving: a client after them gets messages.
  const JsonValue after = coopnav::test::parse_json(read_text(p + "/after.json"));
  CHECK(count_of(after.at("counts"), "/robot/pose") > 0);
  STRCMP_CONTAINS("not JSON", sim_log.c_str());
  STRCMP_CONTAINS("larger than", sim_log.c_str());
  STRCMP_CONTAINS("did not read", sim_log.c_str());
  std::printf("\ndropped: garbage, a 100 MB frame, a client that never read (after %.1f s); the run went on\n",
              noread.at("seconds").number);
  (void)out;
}

TEST(LiveInterop, APortInUseIsOneLineAndExit2AtStartUp) {
  TempDir dir;
  const std::string scenario = write_scenario(dir, "0.5");
  BoundPort taken(true);
  const coopnav::test::CommandOutput r =
      coopnav::test::run_command(std::string("'") + COOPNAV_EXE + "' sim '" + scenario + "' --out '" + dir.path() +
                                 "/out' --foxglove " + std::to_string(taken.port) + " --quiet 2>&1 >/dev/null");
  LONGS_EQUAL_TEXT(2, r.exit_code, r.output.c_str());
  STRCMP_CONTAINS("is in use", r.output.c_str());
  std::size_t lines = 0;
  for (const char c : r.output) lines += c == '\n' ? 1 : 0;
  CHECK_TEXT(lines <= 2, r.output.c_str());  // the error line (after the blank line that ends a progress line)
}

// `coopnav replay` of a recording: trajectory.csv and summary.json rebuilt
// byte for byte the run's; served live again, every message still valid.
TEST(LiveInterop, AReplayRebuildsTheRunsOutputsAndServesTheRecordingLive) {
  TempDir dir;
  const std::string scenario = write_scenario(dir, "0.8");
  const std::string p = dir.path();
  const std::string exe = std::string("'") + COOPNAV_EXE + "'";
  const coopnav::test::CommandOutput sim = coopnav::test::run_command(
      exe + " sim '" + scenario + "' --out '" + p + "/run' --record '" + p + "/run.mcap' --quiet 2>&1");
  CHECK_TEXT(sim.exit_code == 0 || sim.exit_code == 1, sim.output.c_str());
  const coopnav::test::CommandOutput replay =
      coopnav::test::run_command(exe + " replay '" + p + "/run.mcap' --out '" + p + "/rep' --speed 0 2>&1");
  LONGS_EQUAL_TEXT(0, replay.exit_code, replay.output.c_str());
  STRCMP_CONTAINS("(complete)", replay.output.c_str());
  const std::string run_csv = read_text(p + "/run/trajectory.csv");
  CHECK(run_csv.size() > 1000);
  CHECK_TEXT(run_csv == read_text(p + "/rep/trajectory.csv"), "trajectory.csv differs");
  CHECK_TEXT(read_text(p + "/run/summary.json") == read_text(p + "/rep/summary.json"), "summary.json differs");
  CHECK(!cv::imread(p + "/rep/top_view.png").empty());

  BoundPort free_port(false);
  const int port = free_port.port;
  free_port.close();
  const coopnav::test::CommandOutput live =
      coopnav::test::run_command("PORT=" + std::to_string(port) + "; " + exe + " replay '" + p +
                                 "/run.mcap' --foxglove 127.0.0.1:$PORT --speed 8 > '" + p +
                                 "/replay.log' 2>&1 & r=$!; " + node("judge $PORT 4 '" + p + "'") + "; wait $r");
  const JsonValue j = coopnav::test::parse_json(live.output);
  for (std::size_t i = 0; i < j.keys.size(); ++i) CHECK_TEXT(j.keys[i] != "error", j.items[i].text.c_str());
  LONGS_EQUAL_TEXT(0, j.at("invalid").items.size(), "messages that fail their schema");
  CHECK(count_of(j.at("counts"), "/robot/pose") > 50);
  CHECK(count_of(j.at("counts"), "/camera/marker") > 5);
  std::printf("\nreplay: trajectory.csv (%zu bytes) and summary.json as the run's; %.0f /robot/pose served at 8x\n",
              run_csv.size(), count_of(j.at("counts"), "/robot/pose"));
}

#ifdef COOPNAV_CHROMIUM
// Headless Chromium opens the operator page during `coopnav sim --realtime`:
// the images and the top view update (the page's counters), a screenshot is
// kept (LiveInterop_operator_page.png in the test's folder), STOP ends the
// mission "stopped by the operator" with the wheels at zero.
TEST(LiveInterop, TheOperatorPageShowsTheRunAndItsStopEndsTheMission) {
  TempDir dir;
  const std::string scenario = write_scenario(dir, "5.0");
  BoundPort free_port(false);
  const int port = free_port.port;
  free_port.close();
  const std::string shot = std::string(COOPNAV_ARTEFACT_DIR) + "/LiveInterop_operator_page.png";
  const std::string cmd = "PORT=" + std::to_string(port) + "; '" + COOPNAV_EXE + "' sim '" + scenario + "' --out '" +
                          dir.path() + "/out' --realtime --foxglove 127.0.0.1:$PORT --quiet > '" + dir.path() +
                          "/sim.log' 2>&1 & sim=$!; sleep 1; '" + COOPNAV_NODE + "' '" + COOPNAV_PAGE_JUDGE + "' '" +
                          COOPNAV_CHROMIUM + "' $PORT '" + shot + "'; wait $sim; echo \"sim_exit=$?\"";
  const coopnav::test::CommandOutput r = coopnav::test::run_command(cmd);
  const std::size_t at = r.output.rfind("sim_exit=");
  CHECK_TEXT(at != std::string::npos, r.output.c_str());
  const int sim_exit = std::stoi(r.output.substr(at + 9));
  const std::string sim_log = read_text(dir.path() + "/sim.log");
  LONGS_EQUAL_TEXT(1, sim_exit, sim_log.c_str());  // aborted: stopped
  const JsonValue page = coopnav::test::parse_json(r.output.substr(0, at));
  for (std::size_t i = 0; i < page.keys.size(); ++i) CHECK_TEXT(page.keys[i] != "error", page.items[i].text.c_str());
  CHECK_TEXT(page.at("ready").boolean, r.output.c_str());
  CHECK(page.at("page").at("images").at("floor").number >= 3);
  CHECK(page.at("page").at("images").at("marker").number >= 3);
  CHECK(page.at("page").at("topViewDraws").number >= 3);
  CHECK_TEXT(page.at("stopped").boolean, r.output.c_str());
  const JsonValue& after = page.at("state_after");
  STRCMP_EQUAL("aborted", after.at("outcome").text.c_str());
  STRCMP_CONTAINS("stopped by the operator", after.at("abort_reason").text.c_str());
  DOUBLES_EQUAL(0.0, after.at("wheel_cmd_rad_s").at("left").number, 0.0);
  DOUBLES_EQUAL(0.0, after.at("wheel_cmd_rad_s").at("right").number, 0.0);
  const JsonValue summary = coopnav::test::parse_json(read_text(dir.path() + "/out/summary.json"));
  STRCMP_CONTAINS("stopped by the operator", summary.at("abort_reason").text.c_str());
  const cv::Mat png = cv::imread(shot);
  CHECK(!png.empty());
  std::printf("\noperator page: %.0f floor and %.0f marker images, STOP -> \"%s\"; screenshot %s\n",
              page.at("page").at("images").at("floor").number, page.at("page").at("images").at("marker").number,
              after.at("abort_reason").text.c_str(), shot.c_str());
}
#endif
