// Interop: frames from our generated encoder, for every message at several values,
// written as a can-utils `candump -L` log; candied (npm, DBC parser) decodes the log
// from protocols/coopnav.dbc and must agree with our decoder within one LSB of each
// signal; can-utils' log2long must read back the same ids and bytes.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "candump_log.hpp"
#include "codec_test_support.hpp"
#include "strict_json.hpp"

using namespace coopnav;
using namespace coopnav::interop;
using coopnav::test::JsonValue;
using coopnav::test::parse_json;
using namespace coopnav::proto;
using namespace coopnav::proto::test;

namespace {

constexpr int kRandomFramesPerId = 4;  // plus min, max and zero

struct ExpectedSignal {
  const SignalInfo* info = nullptr;
  std::int64_t raw = 0;
  double value = 0.0;  // our decoder's physical value
  std::string label;   // enum: the DBC's value name; otherwise empty
};

struct ExpectedFrame {
  CanFrame frame{};
  std::string name;
  std::vector<ExpectedSignal> signals;
};

std::string run(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run " + command);
  std::string out;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = pclose(pipe);
  if (status != 0) throw std::runtime_error(command + " failed with status " + std::to_string(status));
  return out;
}

// Our encoder's frame for `msg`, and our decoder's view of it.
template <typename Msg>
ExpectedFrame encode_and_decode(const Msg& msg, std::size_t member) {
  ExpectedFrame expected;
  const EncodeStatus status = encode_for(msg, member_node<Msg>(member), expected.frame);
  LONGS_EQUAL_TEXT(static_cast<int>(EncodeStatus::kOk), static_cast<int>(status), Msg::kName);
  Msg back{};
  std::uint8_t node = 0;
  LONGS_EQUAL_TEXT(static_cast<int>(DecodeStatus::kOk), static_cast<int>(decode_for(expected.frame, back, node)),
                   Msg::kName);
  expected.name = find_message(expected.frame.id)->name;
  visit_fields(back, [&]<typename T>(const SignalInfo& sig, const T& field) {
    ExpectedSignal s;
    s.info = &sig;
    s.raw = wire_raw(expected.frame, sig);
    s.value = as_double(field);
    if constexpr (std::is_enum_v<T>) s.label = to_string(field);
    expected.signals.push_back(s);
  });
  return expected;
}

// min, max, zero and random in-range values of every message id.
std::vector<ExpectedFrame> make_frames() {
  std::vector<ExpectedFrame> frames;
  std::mt19937_64 rng(0x1A7E5u);
  for_each_type(AllMessageTypes{}, [&]<typename Msg>() {
    for (std::size_t member = 0; member < member_count<Msg>(); ++member) {
      for (int sample = 0; sample < 3 + kRandomFramesPerId; ++sample) {
        Msg msg{};
        visit_fields(msg, [&]<typename T>(const SignalInfo& sig, T& field) {
          std::int64_t raw = 0;
          if (sample == 0) {
            raw = lowest_valid_raw<T>(sig);
          } else if (sample == 1) {
            raw = highest_valid_raw<T>(sig);
          } else if (sample == 2) {
            raw = zero_raw<T>(sig);
          } else {
            std::uniform_int_distribution<std::int64_t> pick(sig.raw_min, sig.raw_max);
            do {
              raw = pick(rng);
            } while (!raw_is_valid<T>(sig, raw));
          }
          set_from_raw(sig, field, raw);
        });
        frames.push_back(encode_and_decode(msg, member));
      }
    }
  });
  return frames;
}

struct Fixture {
  std::vector<ExpectedFrame> frames;
  std::string log_path;
  JsonValue candied;
  std::string log2long;
  std::string error;  // why the fixture could not be built; empty when it was
};

// Built once: writes the log, runs candied and log2long on it.
const Fixture& fixture() {
  static const Fixture fixture = [] {
    Fixture f;
    try {
      const std::filesystem::path candied_dir =
          std::filesystem::path(COOPNAV_DECODE_SCRIPT).parent_path() / "node_modules" / "candied";
      if (!std::filesystem::exists(candied_dir)) {
        throw std::runtime_error(candied_dir.string() + " is missing: run tools/npm-install tests/interop");
      }
      f.frames = make_frames();
      f.log_path = std::string(COOPNAV_INTEROP_WORK_DIR) + "/protocol_interop.log";
      std::ofstream log(f.log_path);
      std::uint64_t t_us = 1700000000000000ull;
      for (const ExpectedFrame& e : f.frames) {
        log << candump_line(e.frame, t_us, "vcan0") << "\n";
        t_us += 1000;
      }
      log.close();
      f.candied = parse_json(run(std::string("'") + COOPNAV_NODE + "' '" + COOPNAV_DECODE_SCRIPT + "' '" +
                                 COOPNAV_PROJECT_DBC + "' '" + f.log_path + "'"));
      f.log2long = run(std::string("'") + COOPNAV_LOG2LONG + "' < '" + f.log_path + "'");
    } catch (const std::exception& e) {
      f.error = e.what();
    }
    return f;
  }();
  return fixture;
}

const JsonValue* candied_message(std::uint32_t id) {
  for (const JsonValue& msg : fixture().candied.at("messages").items) {
    if (static_cast<std::uint32_t>(msg.at("id").number) == id) return &msg;
  }
  return nullptr;
}

}  // namespace

TEST_GROUP(CandiedInterop){void setup() override{if (!fixture().error.empty()) FAIL(fixture().error.c_str());
}
}
;

TEST(CandiedInterop, ParsesTheDbcWithoutErrors) {
  const JsonValue& errors = fixture().candied.at("errors");
  std::string text;
  for (const JsonValue& e : errors.items) {
    text += "line " + std::to_string(static_cast<int>(e.at("line").number)) + ": " + e.at("message").text + "\n";
  }
  LONGS_EQUAL_TEXT(0, errors.items.size(), text.c_str());
  STRCMP_EQUAL("2.2.0", fixture().candied.at("candied").text.c_str());
  LONGS_EQUAL(kMessageCount, fixture().candied.at("messages").items.size());
}

TEST(CandiedInterop, SeesTheSameLayoutAsOurGenerator) {
  for (const MessageInfo& info : kMessages) {
    const JsonValue* msg = candied_message(info.id);
    CHECK_TEXT(msg != nullptr, info.name);
    STRCMP_EQUAL(info.name, msg->at("name").text.c_str());
    LONGS_EQUAL_TEXT(info.dlc, msg->at("dlc").number, info.name);
    const auto& signals = msg->at("signals").items;
    LONGS_EQUAL_TEXT(info.signal_count, signals.size(), info.name);
    for (std::size_t s = 0; s < info.signal_count; ++s) {
      const SignalInfo& ours = info.signals[s];
      const JsonValue& theirs = signals[s];
      STRCMP_EQUAL(ours.name, theirs.at("name").text.c_str());
      LONGS_EQUAL_TEXT(ours.start_bit, theirs.at("startBit").number, ours.name);
      LONGS_EQUAL_TEXT(ours.length, theirs.at("length").number, ours.name);
      CHECK_TEXT(ours.is_signed == theirs.at("signed").boolean, ours.name);
      STRCMP_EQUAL("Intel", theirs.at("endian").text.c_str());
      DOUBLES_EQUAL_TEXT(ours.factor, theirs.at("factor").number, 0.0, ours.name);
      DOUBLES_EQUAL_TEXT(ours.offset, theirs.at("offset").number, 0.0, ours.name);
      DOUBLES_EQUAL_TEXT(ours.minimum, theirs.at("min").number, 0.0, ours.name);
      DOUBLES_EQUAL_TEXT(ours.maximum, theirs.at("max").number, 0.0, ours.name);
      STRCMP_EQUAL(ours.unit, theirs.at("unit").text.c_str());
    }
  }
}

TEST(CandiedInterop, LogHoldsEveryMessageAtSeveralValues) {
  std::map<std::uint32_t, int> per_id;
  for (const ExpectedFrame& e : fixture().frames) ++per_id[e.frame.id];
  LONGS_EQUAL(kMessageCount, per_id.size());
  for (const auto& [id, count] : per_id) LONGS_EQUAL(3 + kRandomFramesPerId, count);
}

TEST(CandiedInterop, DecodesEveryFrameWithinOneLsbOfOurDecoder) {
  const auto& frames = fixture().candied.at("frames").items;
  LONGS_EQUAL(fixture().frames.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const ExpectedFrame& ours = fixture().frames[i];
    const JsonValue& theirs = frames[i];
    const std::string where = ours.name + " (log line " + std::to_string(i + 1) + ")";
    LONGS_EQUAL_TEXT(ours.frame.id, theirs.at("id").number, where.c_str());
    CHECK_TEXT(theirs.at("name").kind == JsonValue::Kind::kString, where.c_str());
    STRCMP_EQUAL(ours.name.c_str(), theirs.at("name").text.c_str());
    const JsonValue& signals = theirs.at("signals");
    LONGS_EQUAL_TEXT(ours.signals.size(), signals.keys.size(), where.c_str());
    for (const ExpectedSignal& s : ours.signals) {
      const JsonValue& sig = signals.at(s.info->name);
      const std::string what = where + " " + s.info->name;
      LONGS_EQUAL_TEXT(s.raw, static_cast<std::int64_t>(sig.at("raw").number), what.c_str());
      DOUBLES_EQUAL_TEXT(s.value, sig.at("value").number, s.info->factor, what.c_str());
      if (!s.label.empty()) STRCMP_EQUAL(s.label.c_str(), sig.at("label").text.c_str());
    }
  }
}

TEST_GROUP(CanUtilsInterop){void setup() override{if (!fixture().error.empty()) FAIL(fixture().error.c_str());
}
}
;

TEST(CanUtilsInterop, Log2longReadsTheSameIdsAndData) {
  std::vector<CanFrame> read;
  std::string line;
  std::istringstream in(fixture().log2long);
  while (std::getline(in, line)) {
    if (const auto frame = parse_log2long_line(line)) read.push_back(*frame);
  }
  LONGS_EQUAL(fixture().frames.size(), read.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    const CanFrame& ours = fixture().frames[i].frame;
    const std::string where = fixture().frames[i].name + " (log line " + std::to_string(i + 1) + ")";
    LONGS_EQUAL_TEXT(ours.id, read[i].id, where.c_str());
    LONGS_EQUAL_TEXT(0, read[i].flags, where.c_str());
    LONGS_EQUAL_TEXT(ours.dlc, read[i].dlc, where.c_str());
    MEMCMP_EQUAL_TEXT(ours.data, read[i].data, ours.dlc, where.c_str());
  }
}

TEST(CanUtilsInterop, CandumpLineFormat) {
  CanFrame frame{};
  frame.id = 0x101;
  frame.dlc = 3;
  frame.data[0] = 0x30;
  frame.data[1] = 0x75;
  frame.data[2] = 0x0A;
  STRCMP_EQUAL("(1700000000.000100) vcan0 101#30750A", candump_line(frame, 1700000000000100ull, "vcan0").c_str());
}
