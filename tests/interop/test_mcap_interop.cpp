// McapWriter's files judged by @mcap/core (tests/interop/read_mcap.cjs): the
// indexed reader (footer, summary CRC, statistics, chunk indexes, message
// indexes, zstd chunks and their CRCs) reads every message back, per channel
// as written; a writer killed with SIGKILL leaves a file whose completed
// chunks the streaming reader recovers, and no more than the open chunk is lost.
#include <CppUTest/TestHarness.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "coopnav/telemetry/mcap_writer.hpp"
#include "run_command.hpp"
#include "strict_json.hpp"

using coopnav::telemetry::McapWriter;
using coopnav::test::JsonValue;

namespace fs = std::filesystem;

namespace {

JsonValue judge(const std::string& mode, const fs::path& file) {
  const fs::path modules = fs::path(COOPNAV_MCAP_JUDGE).parent_path() / "node_modules" / "@mcap" / "core";
  if (!fs::exists(modules)) FAIL((modules.string() + " is missing: run tools/npm-install tests/interop").c_str());
  const std::string out = coopnav::test::run_command_or_throw(
      std::string("'") + COOPNAV_NODE + "' '" + COOPNAV_MCAP_JUDGE + "' " + mode + " '" + file.string() + "'");
  return coopnav::test::parse_json(out);
}

bool has(const JsonValue& object, const std::string& key) {
  for (const std::string& k : object.keys) {
    if (k == key) return true;
  }
  return false;
}

std::string error_of(const JsonValue& v) {
  return has(v, "error") && v.at("error").kind == JsonValue::Kind::kString ? v.at("error").text : "";
}

std::string pose_json(int i) {
  return "{\"timestamp\":{\"sec\":" + std::to_string(i / 50) + ",\"nsec\":" + std::to_string((i % 50) * 20000000) +
         "},\"frame_id\":\"world\",\"pose\":{\"position\":{\"x\":" + std::to_string(0.01 * i) +
         ",\"y\":0,\"z\":0},\"orientation\":{\"x\":0,\"y\":0,\"z\":0,\"w\":1}}}";
}

}  // namespace

TEST_GROUP(McapInterop) {
  fs::path dir;
  void setup() override {
    dir = fs::path(COOPNAV_INTEROP_WORK_DIR) / ("mcap_" + std::to_string(getpid()));
    fs::create_directories(dir);
  }
  void teardown() override { fs::remove_all(dir); }
};

TEST(McapInterop, TheIndexedReaderReadsEveryMessageBackPerChannel) {
  const fs::path file = dir / "run.mcap";
  McapWriter w(file.string(), McapWriter::Options{8 * 1024, 3, "coopnav interop"});
  const std::uint16_t pose = w.add_schema("foxglove.PoseInFrame", "jsonschema", "{\"type\":\"object\"}");
  const std::uint16_t log = w.add_schema("foxglove.Log", "jsonschema", "{\"type\":\"object\"}");
  const std::uint16_t robot = w.add_channel(pose, "/robot/pose", "json");
  const std::uint16_t humanoid = w.add_channel(pose, "/humanoid/pose", "json", {{"source", "marker"}});
  const std::uint16_t logs = w.add_channel(log, "/log", "json");
  for (int i = 0; i < 3000; ++i) {
    const auto t = static_cast<std::uint64_t>(i) * 20'000'000ull;
    CHECK(w.write(robot, t, pose_json(i)));
    if (i % 3 == 0) CHECK(w.write(humanoid, t + 1, pose_json(i)));
    if (i % 500 == 0) CHECK(w.write(logs, t + 2, "{\"level\":2,\"message\":\"cycle " + std::to_string(i) + "\"}"));
  }
  CHECK(w.finish());
  const JsonValue r = judge("indexed", file);
  STRCMP_EQUAL("", error_of(r).c_str());
  STRCMP_EQUAL("coopnav interop", r.at("library").text.c_str());
  LONGS_EQUAL(w.messages(), r.at("messages").number);
  LONGS_EQUAL(3000, r.at("counts").at("/robot/pose").number);
  LONGS_EQUAL(w.channel_messages(humanoid), r.at("counts").at("/humanoid/pose").number);
  LONGS_EQUAL(6, r.at("counts").at("/log").number);
  CHECK(r.at("ordered").boolean);
  LONGS_EQUAL(w.chunks(), r.at("chunks").number);
  CHECK(w.chunks() > 10);
  STRCMP_EQUAL("zstd", r.at("compression").items.at(0).text.c_str());
  LONGS_EQUAL(2, r.at("schemas").items.size());
  LONGS_EQUAL(3, r.at("channels").items.size());
  const JsonValue& stats = r.at("statistics");
  LONGS_EQUAL(w.messages(), stats.at("messages").number);
  LONGS_EQUAL(w.chunks(), stats.at("chunks").number);
  LONGS_EQUAL(3000, stats.at("counts").at("/robot/pose").number);
  std::printf("\nMCAP: %llu messages in %u zstd chunks, %llu bytes; @mcap/core read all back\n",
              static_cast<unsigned long long>(w.messages()), w.chunks(),
              static_cast<unsigned long long>(w.bytes_written()));
}

TEST(McapInterop, ARecordingWithoutMessagesIsValid) {
  const fs::path file = dir / "empty.mcap";
  McapWriter w(file.string());
  w.add_channel(w.add_schema("foxglove.Log", "jsonschema", "{}"), "/log", "json");
  CHECK(w.finish());
  const JsonValue r = judge("indexed", file);
  STRCMP_EQUAL("", error_of(r).c_str());
  LONGS_EQUAL(0, r.at("messages").number);
  LONGS_EQUAL(0, r.at("chunks").number);
  LONGS_EQUAL(1, r.at("channels").items.size());
}

// A real SIGKILL: a child process records, tells the parent how many messages
// its closed chunks hold once five chunks are on disk, writes ten more into
// the open sixth chunk and waits there until the parent kills it.
TEST(McapInterop, AWriterKilledWithSigkillLeavesItsCompletedChunksReadable) {
  const fs::path file = dir / "killed.mcap";
  int fds[2];
  CHECK(pipe(fds) == 0);
  const pid_t child = fork();
  CHECK(child >= 0);
  if (child == 0) {
    close(fds[0]);
    McapWriter w(file.string(), McapWriter::Options{4 * 1024, 3, "coopnav"});
    const std::uint16_t ch =
        w.add_channel(w.add_schema("foxglove.PoseInFrame", "jsonschema", "{}"), "/robot/pose", "json");
    std::uint64_t in_closed_chunks = 0;
    for (int i = 0;; ++i) {
      const std::uint32_t before = w.chunks();
      w.write(ch, static_cast<std::uint64_t>(i) * 1000, pose_json(i));
      if (w.chunks() == 5 && before == 4) {
        in_closed_chunks = w.messages();
        if (write(fds[1], &in_closed_chunks, sizeof in_closed_chunks) != sizeof in_closed_chunks) _exit(3);
      }
      if (w.chunks() == 5 && w.messages() == in_closed_chunks + 10) {
        for (;;) pause();  // ten messages into the open sixth chunk: killed here
      }
    }
  }
  close(fds[1]);
  std::uint64_t in_closed_chunks = 0;
  const ssize_t n = read(fds[0], &in_closed_chunks, sizeof in_closed_chunks);
  usleep(50'000);  // the child writes its ten messages into the open chunk
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  close(fds[0]);
  CHECK(n == static_cast<ssize_t>(sizeof in_closed_chunks));
  CHECK(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

  const JsonValue indexed = judge("indexed", file);
  CHECK(!error_of(indexed).empty());  // no footer, no summary: the indexed reader refuses it
  const JsonValue stream = judge("stream", file);
  STRCMP_EQUAL("", error_of(stream).c_str());
  LONGS_EQUAL(in_closed_chunks, stream.at("messages").number);  // every message of the closed chunks
  std::printf("\nSIGKILL: the stream reader recovered the %llu messages of the 5 closed chunks (%s)\n",
              static_cast<unsigned long long>(in_closed_chunks), indexed.at("error").text.c_str());
}

// Cut a finished file at many places in its data section: the streaming reader
// never reports a message that was not written, and recovers every message of
// each chunk that ends before the cut (a chunk whose record is whole but whose
// message indexes are cut may come back too: the reader needs no index).
TEST(McapInterop, AFileCutAnywhereGivesBackTheChunksBeforeTheCut) {
  const fs::path file = dir / "whole.mcap";
  std::vector<std::uint64_t> chunk_end_bytes, chunk_end_messages;
  {
    McapWriter w(file.string(), McapWriter::Options{2 * 1024, 3, "coopnav"});
    const std::uint16_t ch =
        w.add_channel(w.add_schema("foxglove.PoseInFrame", "jsonschema", "{}"), "/robot/pose", "json");
    for (int i = 0; i < 400; ++i) {
      const std::uint32_t before = w.chunks();
      w.write(ch, static_cast<std::uint64_t>(i), pose_json(i));
      if (w.chunks() != before) {
        chunk_end_bytes.push_back(w.bytes_written());
        chunk_end_messages.push_back(w.messages());
      }
    }
    CHECK(w.finish());
  }
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  CHECK(chunk_end_bytes.size() >= 5);
  int cuts = 0;
  for (std::size_t cut = 64; cut < chunk_end_bytes.back(); cut += 997, ++cuts) {
    const fs::path part = dir / "cut.mcap";
    std::ofstream(part, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(cut));
    const JsonValue r = judge("stream", part);
    std::size_t whole = 0;  // chunks that end, message indexes included, before the cut
    while (whole < chunk_end_bytes.size() && chunk_end_bytes[whole] <= cut) ++whole;
    const std::uint64_t at_least = whole == 0 ? 0 : chunk_end_messages[whole - 1];
    const std::uint64_t at_most = whole < chunk_end_messages.size() ? chunk_end_messages[whole] : at_least;
    const std::string where = "cut at byte " + std::to_string(cut);
    STRCMP_EQUAL_TEXT("", error_of(r).c_str(), where.c_str());
    const auto got = static_cast<std::uint64_t>(r.at("messages").number);
    CHECK_TEXT(got == at_least || got == at_most, (where + ": " + std::to_string(got) + " messages").c_str());
  }
  std::printf("\n%d cuts of a %zu-byte file: each gave back exactly its closed chunks\n", cuts, bytes.size());
}
