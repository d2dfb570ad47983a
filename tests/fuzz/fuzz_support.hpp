// Helpers shared by the libFuzzer targets of tests/fuzz: reading typed values
// out of the fuzzer's bytes, CAN frames built from them, and the invariant
// check that reports a violation as a crash (libFuzzer saves the input).
//
// Harness code only (preset fuzz): allocates and may be slow; never linked
// into the project's executables.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

#include "coopnav/protocol.hpp"
#include "coopnav/shared/can_frame.hpp"

namespace coopnav::fuzz {

// An invariant failed: name it and abort, which libFuzzer reports as a crash
// and saves the input as crash-<sha1>.
[[noreturn]] inline void invariant_failed(const char* file, int line, const char* what, const std::string& detail) {
  std::fprintf(stderr, "\n%s:%d: fuzz invariant violated: %s%s%s\n", file, line, what, detail.empty() ? "" : ": ",
               detail.c_str());
  std::abort();
}

#define FUZZ_CHECK(cond, detail)                                                       \
  do {                                                                                 \
    if (!(cond)) ::coopnav::fuzz::invariant_failed(__FILE__, __LINE__, #cond, detail); \
  } while (false)

// Reads values front to back; past the end every read gives zeros.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}

  bool empty() const noexcept { return at_ >= size_; }
  std::size_t left() const noexcept { return at_ < size_ ? size_ - at_ : 0; }

  std::uint8_t u8() noexcept { return at_ < size_ ? data_[at_++] : 0; }
  std::uint16_t u16() noexcept { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
  std::uint32_t u32() noexcept { return static_cast<std::uint32_t>(u16()) | (static_cast<std::uint32_t>(u16()) << 16); }
  // A float from 4 raw bytes: every bit pattern, NaN and infinities included.
  float f32() noexcept {
    const std::uint32_t bits = u32();
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }
  // The rest of the input.
  std::string_view rest() noexcept {
    const std::size_t n = left();
    const std::string_view s(reinterpret_cast<const char*>(data_ + at_), n);
    at_ = size_;
    return s;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// One frame from the input, 10 to 14 bytes. The first byte picks the shape so
// that most frames are near the protocol (mutations then reach the decoders):
//   bits 0-1 = 0 or 1: a protocol id (next byte picks the table row) with its DLC;
//            = 2:      a protocol id, any DLC 0..15 (also > 8, which a port must never hand on);
//            = 3:      any 32-bit id, any flags byte, any DLC 0..15.
// Then 8 data bytes (a CanFrame always carries 8; bytes past the DLC are
// whatever the input says, as a driver might leave them).
inline CanFrame frame_from(Bytes& in) noexcept {
  CanFrame f;
  const std::uint8_t shape = in.u8();
  switch (shape & 3u) {
    case 0:
    case 1: {
      const proto::MessageInfo& info = proto::kMessages[in.u8() % proto::kMessageCount];
      f.id = info.id;
      f.dlc = info.dlc;
      break;
    }
    case 2: {
      const proto::MessageInfo& info = proto::kMessages[in.u8() % proto::kMessageCount];
      f.id = info.id;
      f.dlc = static_cast<std::uint8_t>(in.u8() & 15u);
      break;
    }
    default:
      f.id = in.u32();
      f.flags = in.u8();
      f.dlc = static_cast<std::uint8_t>(in.u8() & 15u);
      break;
  }
  for (std::uint8_t& b : f.data) b = in.u8();
  f.timestamp_ns = shape;
  return f;
}

inline std::string describe(const CanFrame& f) {
  char text[96];
  std::snprintf(text, sizeof text, "id 0x%X flags 0x%X dlc %u data %02X %02X %02X %02X %02X %02X %02X %02X", f.id,
                f.flags, f.dlc, f.data[0], f.data[1], f.data[2], f.data[3], f.data[4], f.data[5], f.data[6], f.data[7]);
  return text;
}

template <typename T>
double as_double(const T& value) noexcept {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<double>(static_cast<std::underlying_type_t<T>>(value));
  } else {
    return static_cast<double>(value);
  }
}

namespace detail {

template <typename T>
constexpr bool kIsFamily = requires {
  T::kMemberCount;
};

// The raw bits a signal occupies in a frame's payload.
inline std::uint64_t signal_bits(const CanFrame& f, const proto::SignalInfo& s) noexcept {
  std::uint64_t bits = 0;
  for (unsigned i = 0; i < CanFrame::kMaxDlc && i < f.dlc; ++i) bits |= std::uint64_t{f.data[i]} << (8u * i);
  const std::uint64_t mask = s.length >= 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << s.length) - 1u);
  return (bits >> s.start_bit) & mask;
}

// Decodes `frame` as T if it is one; then: every value finite and inside the
// DBC's [min|max] (widened by one LSB), re-encoding succeeds, gives the same
// id and DLC and the same raw bits in every signal, and decoding that again
// gives values within one LSB of the first decode. Returns whether it was a T.
template <typename T>
bool round_trip_as(const CanFrame& frame) {
  T msg{};
  std::uint8_t node = proto::kNoNode;
  proto::DecodeStatus status;
  if constexpr (kIsFamily<T>) {
    status = decode(frame, msg, node);
  } else {
    status = decode(frame, msg);
  }
  if (status != proto::DecodeStatus::kOk) return false;
  FUZZ_CHECK(frame.is_standard_data(), "decoded a frame that is not classic data: " + describe(frame));
  const proto::MessageInfo* info = proto::find_message(frame.id);
  FUZZ_CHECK(info != nullptr && info->dlc == frame.dlc,
             "decoded a frame the table does not define: " + describe(frame));
  visit_fields(msg, [&](const proto::SignalInfo& s, const auto& field) {
    const double v = as_double(field);
    FUZZ_CHECK(std::isfinite(v), std::string(s.name) + " decoded not finite from " + describe(frame));
    const double lsb = std::fabs(s.factor);
    FUZZ_CHECK(v >= s.minimum - lsb && v <= s.maximum + lsb,
               std::string(s.name) + " = " + std::to_string(v) + " outside the DBC range: " + describe(frame));
  });
  CanFrame again;
  proto::EncodeStatus encoded;
  if constexpr (kIsFamily<T>) {
    encoded = encode(msg, node, again);
  } else {
    encoded = encode(msg, again);
  }
  FUZZ_CHECK(encoded == proto::EncodeStatus::kOk, std::string("re-encoding a decoded ") + T::kName + " failed (" +
                                                      proto::to_string(encoded) + "): " + describe(frame));
  FUZZ_CHECK(again.id == frame.id && again.dlc == frame.dlc && again.flags == 0,
             "re-encoded id/dlc/flags differ: " + describe(frame) + " -> " + describe(again));
  T back{};
  std::uint8_t node_back = proto::kNoNode;
  if constexpr (kIsFamily<T>) {
    FUZZ_CHECK(decode(again, back, node_back) == proto::DecodeStatus::kOk && node_back == node,
               "re-encoded frame does not decode: " + describe(again));
  } else {
    FUZZ_CHECK(decode(again, back) == proto::DecodeStatus::kOk, "re-encoded frame does not decode: " + describe(again));
  }
  // Raw bits of each signal, and the physical values within one LSB.
  std::size_t i = 0;
  double values[16] = {};
  visit_fields(msg, [&](const proto::SignalInfo& s, const auto& field) {
    FUZZ_CHECK(
        signal_bits(frame, s) == signal_bits(again, s),
        std::string(s.name) + ": raw bits changed in the round trip: " + describe(frame) + " -> " + describe(again));
    if (i < 16) values[i++] = as_double(field);
  });
  i = 0;
  visit_fields(back, [&](const proto::SignalInfo& s, const auto& field) {
    const double v = as_double(field);
    if (i < 16) {
      FUZZ_CHECK(std::fabs(v - values[i]) <= std::fabs(s.factor) * (1.0 + 1e-9),
                 std::string(s.name) + ": round trip moved the value by more than one LSB: " + describe(frame));
      ++i;
    }
  });
  return true;
}

template <typename... Ts>
int round_trip_any(const CanFrame& frame, proto::TypeList<Ts...>) {
  return (static_cast<int>(round_trip_as<Ts>(frame)) + ...);
}

}  // namespace detail

// Checks the codec round trip for whichever message `frame` decodes as and
// returns how many message types decoded it (0 or 1: ids are unique).
inline int check_codec_round_trip(const CanFrame& frame) {
  const int decoded = detail::round_trip_any(frame, proto::AllMessageTypes{});
  FUZZ_CHECK(decoded <= 1, "a frame decoded as two message types: " + describe(frame));
  return decoded;
}

}  // namespace coopnav::fuzz
