// McapWriter's own behaviour: the file's frame (magic at both ends, a footer
// that points at the summary), the failure modes (an unwritable path, a full
// disk) and its counters. What a reader makes of the files is judged by
// @mcap/core in tests/interop/test_mcap_interop.cpp.
#include <CppUTest/TestHarness.h>

#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "coopnav/telemetry/mcap_writer.hpp"

using coopnav::telemetry::McapWriter;

namespace {

std::vector<std::uint8_t> read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint64_t u64_at(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | b.at(at + static_cast<std::size_t>(i));
  return v;
}

const std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

}  // namespace

TEST_GROUP(McapWriter) {
  std::filesystem::path dir;
  void setup() override {
    dir = std::filesystem::temp_directory_path() / ("coopnav_mcap_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
  }
  void teardown() override { std::filesystem::remove_all(dir); }
};

TEST(McapWriter, FileStartsAndEndsWithTheMagicAndTheFooterPointsAtTheSummary) {
  const auto path = dir / "a.mcap";
  {
    McapWriter w(path.string(), McapWriter::Options{256, 3, "coopnav test"});
    const std::uint16_t schema = w.add_schema("s", "jsonschema", "{}");
    const std::uint16_t channel = w.add_channel(schema, "/x", "json");
    for (std::uint64_t t = 0; t < 100; ++t) CHECK(w.write(channel, 1000 + t, "{\"a\":1}"));
    CHECK(w.finish());
    CHECK(w.finish());  // idempotent
    UNSIGNED_LONGS_EQUAL(100, w.messages());
    UNSIGNED_LONGS_EQUAL(100, w.channel_messages(channel));
    CHECK(w.chunks() > 1);  // 256-byte chunks: the 100 messages span several
    UNSIGNED_LONGS_EQUAL(std::filesystem::file_size(path), w.bytes_written());
  }
  const std::vector<std::uint8_t> b = read_file(path);
  CHECK(b.size() > 8 + 8 + 34);
  MEMCMP_EQUAL(kMagic, b.data(), 8);
  MEMCMP_EQUAL(kMagic, b.data() + b.size() - 8, 8);
  // Footer: opcode 0x02, length 20, summary start, summary offset start, CRC.
  const std::size_t footer = b.size() - 8 - 29;
  LONGS_EQUAL(0x02, b[footer]);
  UNSIGNED_LONGS_EQUAL(20, u64_at(b, footer + 1));
  const std::uint64_t summary_start = u64_at(b, footer + 9);
  const std::uint64_t summary_offset_start = u64_at(b, footer + 17);
  CHECK(summary_start < summary_offset_start && summary_offset_start < footer);
  LONGS_EQUAL(0x03, b[summary_start]);         // the summary opens with the schema group
  LONGS_EQUAL(0x0F, b[summary_start - 13]);    // right after the data end record
  LONGS_EQUAL(0x0E, b[summary_offset_start]);  // then the summary offsets
}

TEST(McapWriter, UnknownChannelsAndSchemasAreRefused) {
  McapWriter w((dir / "b.mcap").string());
  LONGS_EQUAL(0, w.add_channel(7, "/no-schema", "json"));  // schema 7 does not exist
  CHECK_FALSE(w.write(3, 0, "{}"));
  CHECK(w.ok());
}

TEST(McapWriter, AnUnwritablePathThrowsNamingTheFile) {
  const std::string path = (dir / "missing" / "c.mcap").string();
  try {
    McapWriter w(path);
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    STRCMP_CONTAINS(path.c_str(), e.what());
    STRCMP_CONTAINS("cannot write", e.what());
  }
}

// /dev/full: every write that reaches the device fails with ENOSPC. The first
// chunk to close is refused, the writer says so and takes nothing more.
TEST(McapWriter, AFullDiskPutsTheWriterInTheFailedState) {
  McapWriter w("/dev/full", McapWriter::Options{512, 3, "coopnav"});
  const std::uint16_t channel = w.add_channel(w.add_schema("s", "jsonschema", "{}"), "/x", "json");
  const std::string payload(200, 'x');
  bool refused = false;
  for (int i = 0; i < 100 && !refused; ++i) refused = !w.write(channel, static_cast<std::uint64_t>(i), payload);
  CHECK(refused);
  CHECK_FALSE(w.ok());
  STRCMP_CONTAINS("/dev/full", w.error().c_str());
  STRCMP_CONTAINS(std::strerror(ENOSPC), w.error().c_str());
  CHECK_FALSE(w.write(channel, 1000, payload));
  CHECK_FALSE(w.finish());
}
