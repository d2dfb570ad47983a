// MissionFeed (host/live) recording, without a reader: what it counts, what one cycle
// becomes (the messages' JSON, parsed back), and a disk that fills (the
// recording stops with the reason, push() never blocks or fails the caller's
// work). What the robotics tools make of the files: tests/interop.
#include <CppUTest/TestHarness.h>

#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "coopnav/live/live_server.hpp"
#include "coopnav/live/mission_channels.hpp"
#include "coopnav/live/mission_feed.hpp"
#include "strict_json.hpp"

using namespace coopnav;
using coopnav::test::parse_json;

namespace {

loop::CycleSnapshot snapshot(std::uint64_t cycle, bool with_marker) {
  loop::CycleSnapshot s{};
  s.cycle = cycle;
  s.t_ns = static_cast<std::int64_t>(cycle) * 20'000'000;
  s.robot = {0.01 * static_cast<double>(cycle), 0.5, 0.25};
  s.humanoid = {1.0, 0.5, -0.5};
  s.humanoid_valid = with_marker;
  s.pan_rad = 0.3;
  s.tilt_rad = 0.2;
  s.command = ir::HumanoidCommand::kWalkForward;
  s.phase = navigation::MissionPhase::kStraight;
  return s;
}

}  // namespace

TEST_GROUP(MissionChannels){};

TEST(MissionChannels, APoseIsTimestampedAndItsYawIsAQuaternionAboutZ) {
  const test::JsonValue j = parse_json(live::pose_in_frame_json(1'250'000'000, "world", {1.5, -2.0, 0.5}));
  DOUBLES_EQUAL(1, j.at("timestamp").at("sec").number, 0);
  DOUBLES_EQUAL(250'000'000, j.at("timestamp").at("nsec").number, 0);
  STRCMP_EQUAL("world", j.at("frame_id").text.c_str());
  DOUBLES_EQUAL(1.5, j.at("pose").at("position").at("x").number, 1e-12);
  DOUBLES_EQUAL(-2.0, j.at("pose").at("position").at("y").number, 1e-12);
  DOUBLES_EQUAL(std::sin(0.25), j.at("pose").at("orientation").at("z").number, 1e-12);
  DOUBLES_EQUAL(std::cos(0.25), j.at("pose").at("orientation").at("w").number, 1e-12);
}

TEST(MissionChannels, TheTransformsChainWorldRobotHeadAndHumanoid) {
  pose::PanTiltMount mount;
  mount.pivot_robot_m = Eigen::Vector3d(0.05, 0.0, 0.45);
  const test::JsonValue j = parse_json(live::frame_transforms_json(snapshot(3, true), mount));
  const test::JsonValue& t = j.at("transforms");
  LONGS_EQUAL(3, t.items.size());
  STRCMP_EQUAL("robot", t.items[1].at("parent_frame_id").text.c_str());
  STRCMP_EQUAL("pan_tilt", t.items[1].at("child_frame_id").text.c_str());
  DOUBLES_EQUAL(0.45, t.items[1].at("translation").at("z").number, 1e-12);
  // Rz(pan) Ry(tilt): the quaternion's norm is one and its z part carries the pan.
  const test::JsonValue& q = t.items[1].at("rotation");
  const double norm =
      std::hypot(std::hypot(q.at("x").number, q.at("y").number), std::hypot(q.at("z").number, q.at("w").number));
  DOUBLES_EQUAL(1.0, norm, 1e-12);
  DOUBLES_EQUAL(std::sin(0.15) * std::cos(0.1), q.at("z").number, 1e-12);
  STRCMP_EQUAL("humanoid", t.items[2].at("child_frame_id").text.c_str());
}

TEST(MissionChannels, TheStateNamesThePhaseTheCommandAndTheOutcome) {
  loop::CycleSnapshot s = snapshot(7, false);
  s.outcome = loop::MissionOutcome::kAborted;
  s.abort = loop::AbortReason::kOperatorStop;
  const test::JsonValue j = parse_json(live::state_json(s));
  DOUBLES_EQUAL(7, j.at("cycle").number, 0);
  STRCMP_EQUAL("walk_forward", j.at("ir_command").text.c_str());
  STRCMP_EQUAL("aborted", j.at("outcome").text.c_str());
  STRCMP_EQUAL(loop::to_string(loop::AbortReason::kOperatorStop), j.at("abort_reason").text.c_str());
  for (int i = 0; i < live::kSchemaCount; ++i) {  // every schema is JSON itself
    const test::JsonValue schema = parse_json(live::schema_text(static_cast<live::Schema>(i)));
    STRCMP_EQUAL(std::string(live::schema_name(static_cast<live::Schema>(i))).c_str(), schema.at("title").text.c_str());
  }
}

TEST_GROUP(MissionFeed) {
  std::filesystem::path dir;
  void setup() override {
    dir = std::filesystem::temp_directory_path() / ("coopnav_live_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
  }
  void teardown() override { std::filesystem::remove_all(dir); }
};

TEST(MissionFeed, EveryCycleBecomesItsMessages) {
  live::FeedOptions o;
  o.record_path = (dir / "r.mcap").string();
  o.truth = true;
  o.map_period_ns = 1'000'000'000;
  live::MissionFeed r(o);
  r.log(0, live::LogLevel::kInfo, "start");
  const Pose2D truth{1.0, 2.0, 0.0};
  for (std::uint64_t c = 0; c < 300; ++c) CHECK(r.push(snapshot(c, c % 5 == 0), &truth, &truth));
  const live::FeedReport report = r.finish();
  STRCMP_EQUAL("", report.error.c_str());
  UNSIGNED_LONGS_EQUAL(300, report.snapshots);
  UNSIGNED_LONGS_EQUAL(0, report.snapshots_dropped);
  // robot pose, tf, state, two truths per cycle; a humanoid pose every fifth; one log;
  // /map once a second of the cycles' time (0 .. 5.98 s: 6).
  UNSIGNED_LONGS_EQUAL(300 * 5 + 60 + 1 + 6, report.messages);
  UNSIGNED_LONGS_EQUAL(std::filesystem::file_size(o.record_path), report.bytes);
  UNSIGNED_LONGS_EQUAL(report.bytes, r.finish().bytes);  // idempotent
}

TEST(MissionFeed, ADiskFullAtTheStartIsAStartUpErrorWithTheReason) {
  live::FeedOptions o;
  o.record_path = "/dev/full";  // the schemas and channels alone exceed the stream's buffer
  o.chunk_bytes = 4096;
  try {
    live::MissionFeed r(o);
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    STRCMP_CONTAINS("/dev/full", e.what());
    STRCMP_CONTAINS(std::strerror(ENOSPC), e.what());
  }
}

// A write that fails mid-run (here: the file size limit, EFBIG, as a disk
// that fills): the recording stops with the reason, the feed goes on.
TEST(MissionFeed, AWriteThatFailsMidRunStopsTheRecordingAndTheFeedGoesOn) {
  live::FeedOptions o;
  o.record_path = (dir / "r.mcap").string();
  o.chunk_bytes = 4096;
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 64 * 1024;
  setrlimit(RLIMIT_FSIZE, &small);
  live::FeedReport report;
  {
    live::MissionFeed r(o);
    for (std::uint64_t c = 0; c < 2000; ++c) {
      r.push(snapshot(c, true), nullptr, nullptr);
      if (c % 500 == 0) usleep(30000);  // the feed thread keeps up
    }
    report = r.finish();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  STRCMP_CONTAINS(o.record_path.c_str(), report.error.c_str());
  STRCMP_CONTAINS(std::strerror(EFBIG), report.error.c_str());
  UNSIGNED_LONGS_EQUAL(2000, report.snapshots);                   // every cycle still taken
  CHECK(std::filesystem::file_size(o.record_path) <= 64 * 1024);  // nothing after the failure
}

TEST(MissionFeed, APathThatCannotBeWrittenIsAStartUpError) {
  live::FeedOptions o;
  o.record_path = (dir / "no" / "such" / "r.mcap").string();
  CHECK_THROWS(std::runtime_error, live::MissionFeed{o});
}

TEST_GROUP(ListenAddress){};

TEST(ListenAddress, APortAloneIsLoopbackAndAnAddressMayBeGiven) {
  const live::ListenAddress a = live::parse_listen_address("8765");
  STRCMP_EQUAL("127.0.0.1", a.address.c_str());
  LONGS_EQUAL(8765, a.port);
  const live::ListenAddress b = live::parse_listen_address("0.0.0.0:9000");
  STRCMP_EQUAL("0.0.0.0", b.address.c_str());
  LONGS_EQUAL(9000, b.port);
  const live::ListenAddress c = live::parse_listen_address("[::1]:9001");
  STRCMP_EQUAL("::1", c.address.c_str());
  LONGS_EQUAL(9001, c.port);
  for (const char* bad : {"", "x", "70000", "localhost:80", "1.2.3.4:", "12a", ":80"}) {
    CHECK_THROWS(std::invalid_argument, live::parse_listen_address(bad));
  }
}

TEST_GROUP(FeedTopics){};

TEST(FeedTopics, TheServerAdvertisesTheRecordingsTopicsInOrder) {
  live::FeedOptions o;
  LONGS_EQUAL(7, live::feed_topics(o).size());  // no truth, no cameras
  o.truth = true;
  o.floor_width_px = 160;
  o.floor_height_px = 120;
  o.marker_width_px = 320;
  o.marker_height_px = 240;
  const std::vector<live::ServerChannel> channels = live::server_channels(o);
  LONGS_EQUAL(live::kTopicCount - 1, channels.size());  // /run/summary: the recording only
  STRCMP_EQUAL("/robot/pose", channels.front().topic.c_str());
  STRCMP_EQUAL("foxglove.CompressedImage", channels[7].schema_name.c_str());
  for (const live::ServerChannel& c : channels) {
    const auto schema = parse_json(c.schema);  // every schema is JSON
    CHECK(schema.keys.size() >= 3);
  }
}
