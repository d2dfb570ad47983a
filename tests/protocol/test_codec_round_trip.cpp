// Round trip of every message of protocols/coopnav.dbc through the generated codec
// at minimum, maximum, zero and random in-range values. Each case checks the bits
// on the wire with an independent reader and the decoded physical values.
#include <CppUTest/TestHarness.h>

#include <random>

#include "codec_test_support.hpp"

using namespace coopnav;
using namespace coopnav::proto;
using namespace coopnav::proto::test;

namespace {

// Encodes a message whose every signal gets pick<T>(sig), checks wire and decode.
// Returns how many (message id) table rows were exercised.
template <typename Pick>
std::size_t check_every_message(Pick pick, int samples_per_id) {
  std::mt19937_64 rng(0xC00Bu);
  std::size_t ids = 0;
  for_each_type(AllMessageTypes{}, [&]<typename Msg>() {
    for (std::size_t member = 0; member < member_count<Msg>(); ++member) {
      ++ids;
      for (int sample = 0; sample < samples_per_id; ++sample) {
        Msg msg{};
        std::int64_t raws[Msg::kSignalCount] = {};
        std::size_t k = 0;
        visit_fields(msg, [&]<typename T>(const SignalInfo& sig, T& field) {
          raws[k] = pick.template operator()<T>(sig, rng);
          set_from_raw(sig, field, raws[k]);
          ++k;
        });
        const std::string where = std::string(Msg::kName) + " id " + std::to_string(member_id<Msg>(member));
        CanFrame frame{};
        LONGS_EQUAL_TEXT(static_cast<int>(EncodeStatus::kOk),
                         static_cast<int>(encode_for(msg, member_node<Msg>(member), frame)), where.c_str());
        LONGS_EQUAL_TEXT(member_id<Msg>(member), frame.id, where.c_str());
        LONGS_EQUAL_TEXT(Msg::kDlc, frame.dlc, where.c_str());
        LONGS_EQUAL_TEXT(0, frame.flags, where.c_str());
        for (std::size_t s = 0; s < Msg::kSignalCount; ++s) {
          LONGS_EQUAL_TEXT(raws[s], wire_raw(frame, Msg::kSignals[s]),
                           describe(Msg::kName, Msg::kSignals[s], raws[s]).c_str());
        }
        for (unsigned byte = Msg::kDlc; byte < CanFrame::kMaxDlc; ++byte) {
          LONGS_EQUAL_TEXT(0, frame.data[byte], where.c_str());
        }
        Msg back{};
        std::uint8_t node = 0;
        LONGS_EQUAL_TEXT(static_cast<int>(DecodeStatus::kOk), static_cast<int>(decode_for(frame, back, node)),
                         where.c_str());
        LONGS_EQUAL_TEXT(member_node<Msg>(member), node, where.c_str());
        k = 0;
        visit_fields(back, [&]<typename T>(const SignalInfo& sig, const T& field) {
          const std::string what = describe(Msg::kName, sig, raws[k]);
          // Within a hundredth of an LSB of the DBC's physical value (float rounding only).
          DOUBLES_EQUAL_TEXT(physical_of(sig, raws[k]), as_double(field), sig.factor * 0.01, what.c_str());
          ++k;
        });
      }
    }
  });
  return ids;
}

}  // namespace

TEST_GROUP(ProtocolRoundTrip){};

TEST(ProtocolRoundTrip, EveryMessageAtMinimum) {
  const std::size_t ids = check_every_message(
      []<typename T>(const SignalInfo& sig, std::mt19937_64&) { return lowest_valid_raw<T>(sig); }, 1);
  LONGS_EQUAL(kMessageCount, ids);
}

TEST(ProtocolRoundTrip, EveryMessageAtMaximum) {
  const std::size_t ids = check_every_message(
      []<typename T>(const SignalInfo& sig, std::mt19937_64&) { return highest_valid_raw<T>(sig); }, 1);
  LONGS_EQUAL(kMessageCount, ids);
}

TEST(ProtocolRoundTrip, EveryMessageAtZero) {
  const std::size_t ids =
      check_every_message([]<typename T>(const SignalInfo& sig, std::mt19937_64&) { return zero_raw<T>(sig); }, 1);
  LONGS_EQUAL(kMessageCount, ids);
}

TEST(ProtocolRoundTrip, EveryMessageAtRandomInRangeValues) {
  const std::size_t ids = check_every_message(
      []<typename T>(const SignalInfo& sig, std::mt19937_64& rng) {
        std::uniform_int_distribution<std::int64_t> pick(sig.raw_min, sig.raw_max);
        std::int64_t raw = pick(rng);
        while (!raw_is_valid<T>(sig, raw)) raw = pick(rng);
        return raw;
      },
      200);
  LONGS_EQUAL(kMessageCount, ids);
}

namespace {

// Round trip evaluated by the compiler: proves encode/decode are usable in constexpr.
constexpr bool constexpr_round_trip() {
  WheelOdometry odom{};
  odom.encoder_count = -8388608;
  odom.measured_velocity_rad_s = -32.768f;
  odom.state = BoardState::kEstop;
  odom.error_flags = BoardErrorFlags::kOverCurrent | BoardErrorFlags::kCanErrors;
  odom.sequence = 255;
  CanFrame frame{};
  if (encode(odom, kNodeWheelR, frame) != EncodeStatus::kOk) return false;
  WheelOdometry back{};
  std::uint8_t node = 0;
  if (decode(frame, back, node) != DecodeStatus::kOk) return false;
  return node == kNodeWheelR && back.encoder_count == -8388608 && back.state == BoardState::kEstop &&
         back.error_flags == (BoardErrorFlags::kOverCurrent | BoardErrorFlags::kCanErrors) && back.sequence == 255;
}
static_assert(constexpr_round_trip(), "encode/decode must work at compile time");

}  // namespace

TEST(ProtocolRoundTrip, RoundTripAlsoRunsAtRunTime) { CHECK(constexpr_round_trip()); }
