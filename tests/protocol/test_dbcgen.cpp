// tools/dbcgen.py refuses malformed DBC files with `file:line: error: message`
// and a non-zero exit, and accepts the project's DBC. Runs the real generator
// (paths from CMake) on the files in tests/protocol/bad/.
#include <CppUTest/TestHarness.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>

#include "run_command.hpp"

namespace {

struct Run {
  int exit_code = -1;
  std::string stderr_text;
};

Run run_generator(const std::string& dbc_path, const std::string& extra = "--check") {
  // stderr to the pipe, stdout discarded.
  const std::string command =
      std::string("'") + COOPNAV_PYTHON + "' '" + COOPNAV_DBCGEN + "' '" + dbc_path + "' " + extra + " 2>&1 >/dev/null";
  const coopnav::test::CommandOutput r = coopnav::test::run_command(command);
  Run run;
  run.exit_code = r.exit_code;
  run.stderr_text = r.output;
  return run;
}

std::string bad(const std::string& name) { return std::string(COOPNAV_BAD_DBC_DIR) + "/" + name; }

std::string unescape(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) {
      out += text[i + 1] == 'n' ? '\n' : text[i + 1];
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

// Every file of tests/protocol/bad/ checked once through the generator's main() in a
// single Python process (dbcgen_batch.py): one interpreter start-up for the whole suite.
const std::map<std::string, Run>& bad_runs() {
  static const std::map<std::string, Run> runs = [] {
    std::string command =
        std::string("'") + COOPNAV_PYTHON + "' '" + COOPNAV_DBCGEN_BATCH + "' '" + COOPNAV_DBCGEN + "'";
    for (const auto& entry : std::filesystem::directory_iterator(COOPNAV_BAD_DBC_DIR)) {
      if (entry.path().extension() == ".dbc") command += " '" + entry.path().string() + "'";
    }
    std::map<std::string, Run> out;
    std::istringstream lines(coopnav::test::run_command(command).output);
    std::string line;
    while (std::getline(lines, line)) {
      const std::size_t tab1 = line.find('\t');
      const std::size_t tab2 = line.find('\t', tab1 + 1);
      if (tab1 == std::string::npos || tab2 == std::string::npos) continue;
      Run run;
      run.exit_code = std::stoi(line.substr(tab1 + 1, tab2 - tab1 - 1));
      run.stderr_text = unescape(line.substr(tab2 + 1));
      out[line.substr(0, tab1)] = run;
    }
    return out;
  }();
  return runs;
}

// The generator exits 1 and names `file:line:` plus the phrase a person acts on.
void expect_rejected(const char* file, int line, const char* phrase) {
  const auto found = bad_runs().find(file);
  CHECK_TEXT(found != bad_runs().end(), file);
  const Run& run = found->second;
  LONGS_EQUAL_TEXT(1, run.exit_code, run.stderr_text.c_str());
  const std::string where = bad(file) + ":" + std::to_string(line) + ": error: ";
  STRCMP_CONTAINS(where.c_str(), run.stderr_text.c_str());
  STRCMP_CONTAINS(phrase, run.stderr_text.c_str());
}

}  // namespace

TEST_GROUP(DbcgenRejects){};

TEST(DbcgenRejects, BadSignalSyntax) { expect_rejected("bad_sg_syntax.dbc", 6, "bad SG_ syntax"); }
TEST(DbcgenRejects, OverlappingSignals) { expect_rejected("overlapping_signals.dbc", 7, "overlaps Speed"); }
TEST(DbcgenRejects, SignalPastTheDlc) { expect_rejected("signal_past_dlc.dbc", 7, "run past the DLC of 2 bytes"); }
TEST(DbcgenRejects, DuplicateId) { expect_rejected("duplicate_id.dbc", 8, "reuses id 256"); }
TEST(DbcgenRejects, FamilyMembersThatDiffer) {
  expect_rejected("family_members_differ.dbc", 9, "signal Speed is defined differently");
}
TEST(DbcgenRejects, BigEndianSignal) { expect_rejected("big_endian.dbc", 6, "big-endian (@0) signals are forbidden"); }
TEST(DbcgenRejects, CanopenHeartbeatRange) { expect_rejected("canopen_reserved_id.dbc", 5, "reserved by CANopen"); }
TEST(DbcgenRejects, CanopenNmtId) { expect_rejected("canopen_nmt_id.dbc", 5, "reserved by CANopen (0x000)"); }
TEST(DbcgenRejects, ExtendedId) { expect_rejected("extended_id.dbc", 5, "not an 11-bit standard id"); }
TEST(DbcgenRejects, RangeWiderThanTheBits) { expect_rejected("range_exceeds_bits.dbc", 6, "16 signed bits hold"); }
TEST(DbcgenRejects, CommentOverTwoLines) { expect_rejected("multiline_comment.dbc", 8, "unterminated string"); }
TEST(DbcgenRejects, ValueTableWithoutCppType) { expect_rejected("val_without_type.dbc", 8, "CoopnavEnum"); }
TEST(DbcgenRejects, FlagsThatAreNotSingleBits) { expect_rejected("flags_not_single_bit.dbc", 10, "3 is not"); }
TEST(DbcgenRejects, ValueTableOfUnknownMessage) { expect_rejected("unknown_message.dbc", 8, "message id 300"); }
TEST(DbcgenRejects, SemicolonInComment) { expect_rejected("semicolon_in_comment.dbc", 8, "may not contain ';'"); }
TEST(DbcgenRejects, IdInTheBootloaderRange) { expect_rejected("bootloader_id.dbc", 5, "reserved for the bootloader"); }
TEST(DbcgenRejects, BootloaderMessageOutsideItsRange) {
  expect_rejected("bootloader_name_outside.dbc", 5, "needs an id in the bootloader range");
}
TEST(DbcgenRejects, MultiplexedSignal) { expect_rejected("multiplexed.dbc", 6, "multiplexed signals"); }

TEST(DbcgenRejects, EveryFileInTheBadFolder) {
  CHECK(bad_runs().size() >= 17);
  for (const auto& [name, run] : bad_runs()) {
    LONGS_EQUAL_TEXT(1, run.exit_code, name.c_str());
    STRCMP_CONTAINS((bad(name) + ":").c_str(), run.stderr_text.c_str());
  }
}

TEST(DbcgenRejects, RealCommandLineExitsWithStatusOne) {
  const Run run = run_generator(bad("overlapping_signals.dbc"));
  LONGS_EQUAL_TEXT(1, run.exit_code, run.stderr_text.c_str());
  STRCMP_CONTAINS((bad("overlapping_signals.dbc") + ":7: error: ").c_str(), run.stderr_text.c_str());
}

TEST(DbcgenRejects, MissingFile) {
  const Run run = run_generator(bad("no_such_file.dbc"));
  LONGS_EQUAL(1, run.exit_code);
  STRCMP_CONTAINS("cannot read the DBC", run.stderr_text.c_str());
}

TEST_GROUP(DbcgenAccepts){};

TEST(DbcgenAccepts, TheProjectDbc) {
  const Run run = run_generator(COOPNAV_PROJECT_DBC);
  LONGS_EQUAL_TEXT(0, run.exit_code, run.stderr_text.c_str());
  STRCMP_EQUAL("", run.stderr_text.c_str());
}

namespace {

// `dbcgen.py coopnav.dbc --markdown -`, run once.
const std::string& markdown() {
  static const std::string text = [] {
    const std::string command =
        std::string("'") + COOPNAV_PYTHON + "' '" + COOPNAV_DBCGEN + "' '" + COOPNAV_PROJECT_DBC + "' --markdown -";
    coopnav::test::CommandOutput r = coopnav::test::run_command(command);
    return r.exit_code == 0 ? r.output : std::string();
  }();
  return text;
}

}  // namespace

TEST(DbcgenAccepts, MarkdownListsEveryMessage) {
  STRCMP_CONTAINS("| 0x001 | EMERGENCY_STOP | 1 | event |", markdown().c_str());
  STRCMP_CONTAINS("| 0x182 | WHEEL_R_ODOM | 8 | 10 | WHEEL_R | `WheelOdometry` | 2 |", markdown().c_str());
  STRCMP_CONTAINS("`velocity_setpoint_rad_s`", markdown().c_str());
}

TEST(DbcgenAccepts, DocsHoldTheCurrentMessageList) {
  CHECK(!markdown().empty());
  std::ifstream doc(COOPNAV_PROTOCOL_DOC);
  const std::string text((std::istreambuf_iterator<char>(doc)), std::istreambuf_iterator<char>());
  // Out of date: run tools/dbcgen.py protocols/coopnav.dbc --markdown - and paste it into docs/protocol.md.
  CHECK_TEXT(text.find(markdown()) != std::string::npos, "docs/protocol.md: the message list is not the DBC's");
}
