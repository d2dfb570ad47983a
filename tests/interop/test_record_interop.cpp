// `coopnav sim --record FILE.mcap` (the built executable) judged by the
// robotics tools' own libraries: @mcap/core reads the recording through its
// indexes, and every message validates (ajv) against its channel's schema in
// the file and, for the foxglove.* channels, against @foxglove/schemas' JSON
// schema; one message per cycle on /robot/pose, /tf, /state and the truth
// channels, as many cycles as trajectory.csv has rows, and one /humanoid/pose
// per marker pose the loop solved.
#include <CppUTest/TestHarness.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

#include "run_command.hpp"
#include "strict_json.hpp"
#include "temp_files.hpp"

using coopnav::test::JsonValue;
using coopnav::test::read_text;
using coopnav::test::TempDir;

namespace {

// straight5m with a 0.5 m mission: a short run.
std::string write_short_scenario(const TempDir& dir) {
  std::string t = read_text(std::string(COOPNAV_SCENARIO_DIR) + "/straight5m.yaml");
  const std::string from = "  - straight_m: 5.0";
  const std::size_t at = t.find(from);
  if (at == std::string::npos) throw std::logic_error("straight5m.yaml: no '" + from + "'");
  t.replace(at, from.size(), "  - straight_m: 0.5");
  const std::string path = dir.path() + "/short.yaml";
  coopnav::test::write_text(path, t);
  return path;
}

std::size_t rows_of(const std::string& csv) {
  std::size_t lines = 0;
  for (const char c : csv) lines += c == '\n' ? 1 : 0;
  return lines == 0 ? 0 : lines - 1;  // the header
}

double count_of(const JsonValue& counts, const std::string& key) {
  for (std::size_t i = 0; i < counts.keys.size(); ++i) {
    if (counts.keys[i] == key) return counts.items[i].number;
  }
  return 0.0;
}

}  // namespace

TEST_GROUP(RecordInterop){};

TEST(RecordInterop, ASimRecordingIsReadAndEveryMessageMatchesTheFoxgloveSchemas) {
  TempDir dir;
  const std::string scenario = write_short_scenario(dir);
  const std::string mcap = dir.path() + "/run.mcap";
  const coopnav::test::CommandOutput sim =
      coopnav::test::run_command(std::string("'") + COOPNAV_EXE + "' sim '" + scenario + "' --out '" + dir.path() +
                                 "/out' --record '" + mcap + "' --quiet 2>&1");
  STRCMP_CONTAINS("recorded: ", sim.output.c_str());
  CHECK_TEXT(sim.exit_code == 0 || sim.exit_code == 1, sim.output.c_str());  // a mission's end, not a start-up error
  const std::size_t cycles = rows_of(read_text(dir.path() + "/out/trajectory.csv"));
  CHECK(cycles > 100);

  const JsonValue r = coopnav::test::parse_json(coopnav::test::run_command_or_throw(
      std::string("'") + COOPNAV_NODE + "' '" + COOPNAV_MCAP_JUDGE + "' validate '" + mcap + "'"));
  for (std::size_t i = 0; i < r.keys.size(); ++i) CHECK_TEXT(r.keys[i] != "error", r.items[i].text.c_str());
  LONGS_EQUAL_TEXT(0, r.at("invalid").items.size(), "messages that fail their schema");
  const JsonValue& counts = r.at("counts");
  const JsonValue& checked = r.at("checked");
  for (const char* topic : {"/robot/pose", "/tf", "/state", "/truth/robot/pose", "/truth/humanoid/pose"}) {
    DOUBLES_EQUAL_TEXT(static_cast<double>(cycles), count_of(counts, topic), 0.0, topic);
    DOUBLES_EQUAL_TEXT(count_of(counts, topic), count_of(checked, std::string("file:") + topic), 0.0, topic);
  }
  for (const char* topic : {"/robot/pose", "/humanoid/pose", "/tf", "/log", "/truth/robot/pose"}) {
    DOUBLES_EQUAL_TEXT(count_of(counts, topic), count_of(checked, std::string("foxglove:") + topic), 0.0, topic);
  }
  // One /humanoid/pose per marker pose the loop solved (summary.json's counters).
  const JsonValue summary = coopnav::test::parse_json(read_text(dir.path() + "/out/summary.json"));
  const JsonValue& loop = summary.at("counters");
  CHECK(loop.at("marker_found").number > 10);
  DOUBLES_EQUAL(loop.at("marker_found").number - loop.at("pose_failures").number, count_of(counts, "/humanoid/pose"),
                0.0);
  DOUBLES_EQUAL(static_cast<double>(cycles), loop.at("cycles").number, 0.0);
  CHECK(count_of(counts, "/log") >= 2);  // the start and the end
  DOUBLES_EQUAL(r.at("messages").number, r.at("statistics").at("messages").number, 0.0);
  std::printf("\nrecording of %zu cycles: %.0f messages in %.0f chunks, all valid (%s)\n", cycles,
              r.at("messages").number, r.at("chunks").number, std::filesystem::path(mcap).filename().c_str());
}
